#pragma once
// The link model's times at the lockstep boundary (protocols/lockstep.hpp),
// where times are whole microseconds and bytes travel as ByteRuns (byte i of
// a run complete at first_us + i * spacing_ns / 1000).
//
//   port's Done tx run  --sent_ns_of_run()-->  Link::send()
//   Link::take_due()    --to_byte_runs()---->  Grant rx runs
#include <cstdint>
#include <span>
#include <vector>

#include "protocols/lockstep.hpp"
#include "rig/links/line_model.hpp"

namespace rig::links {

// Nanoseconds one character lasts on this line, rounded to the nearest ns
// (the spacing_ns a run at this baud carries).
uint32_t char_spacing_ns(const LineConfig& line);

// A port reports each byte when its stop bit is complete; the link model
// wants the time the first byte left TX: one character time earlier (0 at
// the least).
TimeNs sent_ns_of_run(const protocols::lockstep::ByteRun& run, const LineConfig& line);

// Deliveries as grant runs on `usart`: each byte's time is its delivery time
// rounded up to the microsecond (never early), and a run goes on for as long
// as some spacing makes first_us + i * spacing_ns / 1000 give exactly each of
// its bytes' times (spacing_ns when it does; count fits its u16), so the port
// reproduces every byte's time. A run has no sub-microsecond phase, so a
// long burst takes a few runs rather than one. A byte with line_flags is a
// run of its own carrying them.
std::vector<protocols::lockstep::ByteRun> to_byte_runs(std::span<const Delivery> deliveries,
                                                       uint8_t usart, uint32_t spacing_ns);

}  // namespace rig::links
