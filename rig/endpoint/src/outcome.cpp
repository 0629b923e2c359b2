#include "rig/endpoint/firmware_endpoint.hpp"

namespace rig::endpoint {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::done: return "done";
    case Outcome::hung: return "hung";
    case Outcome::crashed: return "crashed";
    case Outcome::exited: return "exited";
    case Outcome::faulted: return "faulted";
    case Outcome::protocol_error: return "protocol error";
    case Outcome::io_error: return "i/o error";
  }
  return "?";
}

}  // namespace rig::endpoint
