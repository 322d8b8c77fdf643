#include "rcbf/qp/problem.hpp"

namespace rcbf::qp {

const char* toString(Status s) {
  switch (s) {
    case Status::Solved: return "solved";
    case Status::PrimalInfeasible: return "primal_infeasible";
    case Status::NonConvex: return "non_convex";
    case Status::InvalidInput: return "invalid_input";
    case Status::MaxIterations: return "max_iterations";
    case Status::Inaccurate: return "inaccurate";
  }
  return "unknown";
}

}  // namespace rcbf::qp
