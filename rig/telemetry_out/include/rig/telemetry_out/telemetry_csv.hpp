#pragma once
// The ground station's log, ground_station.csv: one row per radio packet
// received, in arrival order, one column per field of every telemetry
// record kind (protocols/telemetry.hpp), so any CSV reader takes it:
//
//   t_s,kind,time_ms,roll_cdeg,...,decided_age_ms,payload_bytes
//
// t_s is the rig's time of reception (6 decimals), kind the record's kind
// (attitude, position, motors, status, lgmd, faults, escape_decision, or
// undecodable for a packet that did not decode), then the fields in the
// order the record carries them, empty in the columns of other kinds.
// Integers are written in decimal (flag words too), enumerations by name
// (mode hover, last_command right, decision accepted), the potentials with
// 9 significant digits: the f32 the detector sent, exactly. The text
// depends only on the values, so the same seed gives the same bytes.
#include <cstddef>
#include <string>
#include <vector>

#include "protocols/telemetry.hpp"

namespace rig::telemetry_out {

struct TelemetryCsvGroup {
  const char* kind;
  std::vector<const char*> fields;  // with the unit in the name, as on the wire
};
// Every kind and its fields, in column order (undecodable last).
const std::vector<TelemetryCsvGroup>& telemetry_csv_groups();
// t_s, kind, time_ms, then every group's fields.
std::vector<std::string> telemetry_csv_columns();
std::string telemetry_csv_header();  // with its newline
std::string telemetry_csv_row(double t_s, const protocols::TelemetryMessage& m);
std::string telemetry_csv_undecodable_row(double t_s, size_t payload_bytes);

}  // namespace rig::telemetry_out
