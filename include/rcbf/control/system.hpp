#pragma once
// The system interface of the controllers: what a *nominal* control-affine model  x' = f(x) + g(x) u  supplies at a
// state x (paper eqs. 1-2, 12, 17, 20). The controller never sees the true model; the same interface describes
// the members of the "true model" family given to the uncertainty estimator (uncertainty.hpp).
#include <Eigen/Dense>

#include <memory>

namespace rcbf::control {

// Sizes of one system. The outputs have relative degree two and the decoupling matrix is square:
// n_outputs == n_inputs (eq. 3 needs (L_g L_f y)^-1).
struct Dimensions {
  int n_state = 0;        // n, length of x
  int n_outputs = 0;      // m, outputs y(x) (relative degree two), eq. (1)
  int n_inputs = 0;       // inputs u, must equal n_outputs
  int n_barriers = 0;     // safety functions h_j(x) >= 0 of relative degree one (after eq. (20) if needed)
  int n_constraints = 0;  // model-dependent rows of  A_c^u(x) u <= b_c^u(x), eq. (12)
};

// Throws std::invalid_argument naming the field if a size is negative or n_outputs != n_inputs or n_outputs == 0.
void validate(const Dimensions& dims);

// Everything the controllers need from a model at one state x. Allocated once with resize(); a model's
// evaluate() only writes into it (no allocation per control step).
struct AffineTerms {
  // Outputs, eq. (2):  y'' = Lf2y + LgLfy u.
  Eigen::VectorXd y;      // m, output value y(x)
  Eigen::VectorXd dy;     // m, output velocity y'(x) = L_f y(x)
  Eigen::VectorXd Lf2y;   // m, L_f^2 y(x)
  Eigen::MatrixXd LgLfy;  // m x m, decoupling matrix L_g L_f y(x), invertible
  // Barriers, one row per safety function h_j (relative degree one; use positionBarrier() of barrier.hpp for a
  // relative-degree-two position constraint g_j, eq. (20)):  h_j' = Lfh_j + Lgh_j u.
  Eigen::VectorXd h;      // n_b, h_j(x), safe when >= 0 (eq. 15)
  Eigen::VectorXd Lfh;    // n_b, L_f h_j(x)
  Eigen::MatrixXd Lgh;    // n_b x m, row j = L_g h_j(x)
  // Model-dependent state / input constraints, eq. (12):  Acu(x) u <= bcu(x)  (e.g. contact force rows).
  Eigen::MatrixXd Acu;    // k x m
  Eigen::VectorXd bcu;    // k

  AffineTerms() = default;
  explicit AffineTerms(const Dimensions& dims) { resize(dims); }
  // Allocates all members for dims (values set to zero).
  void resize(const Dimensions& dims);
  // Throws std::invalid_argument naming the member if a size differs from dims or a value is not finite.
  void validate(const Dimensions& dims) const;
};

class AffineSystem;

// The per-thread scratch of one system (Crocoddyl's createData, Pinocchio's Model / Data): created by
// AffineSystem::createData(), used only with the system that created it and only by one thread at a time; it must
// not outlive that system. The base class is what a system without scratch uses; a system with scratch derives
// its own data from it.
class SystemData {
 public:
  explicit SystemData(const AffineSystem& owner) : owner_(&owner) {}
  virtual ~SystemData() = default;
  SystemData(const SystemData&) = delete;
  SystemData& operator=(const SystemData&) = delete;
  // True if `system` created this data.
  bool createdBy(const AffineSystem& system) const { return owner_ == &system; }

 private:
  const AffineSystem* owner_;
};

// A nominal (or true) model as seen by the controller. A system is immutable after construction and may be shared
// between threads (as const& or shared_ptr<const>): evaluate() is const and keeps all its scratch in `data`, one
// data object per thread.
class AffineSystem {
 public:
  virtual ~AffineSystem() = default;
  virtual Dimensions dimensions() const = 0;
  // A new data object for this system (allocates; once per thread, not per step). The default is an empty
  // SystemData, for systems without scratch.
  virtual std::unique_ptr<SystemData> createData() const { return std::make_unique<SystemData>(*this); }
  // Fills `out` (already resized to dimensions()) with the terms at state x (length n_state), using `data` (from
  // this system's createData()) as scratch. Must not allocate if it can avoid it.
  virtual void evaluate(SystemData& data, const Eigen::VectorXd& x, AffineTerms& out) const = 0;
};

}  // namespace rcbf::control
