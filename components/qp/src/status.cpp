// Printable names of the solver status codes.
#include "passid/qp/status.hpp"

namespace passid::qp {

const char* to_string(Status status) {
  switch (status) {
    case Status::Optimal:
      return "optimal";
    case Status::Infeasible:
      return "infeasible";
    case Status::IterationLimit:
      return "iteration limit";
    case Status::TimeLimit:
      return "time limit";
    case Status::NotConvex:
      return "not convex";
    case Status::BadInput:
      return "bad input";
  }
  return "unknown";
}

}  // namespace passid::qp
