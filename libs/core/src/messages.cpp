#include "trustalloc/core/messages.hpp"

namespace trustalloc {

const char* rejection_key(Rejection r) {
  switch (r) {
    case Rejection::WrongDimension:
      return "wrong_dimension";
    case Rejection::NotFinite:
      return "not_finite";
    case Rejection::OutOfRange:
      return "out_of_range";
    case Rejection::UnknownAgent:
      return "unknown_agent";
    case Rejection::UnknownTask:
      return "unknown_task";
    case Rejection::NotAssignee:
      return "not_assignee";
    case Rejection::Duplicate:
      return "duplicate";
    case Rejection::Stale:
      return "stale";
    case Rejection::Undecodable:
      return "undecodable";
    case Rejection::Impostor:
      return "impostor";
    case Rejection::UnknownSource:
      return "unknown_source";
  }
  return "unknown";
}

}  // namespace trustalloc
