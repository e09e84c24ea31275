#pragma once
// iTaSC control over several kinematic chains at once (thesis 3.2: "Multiple kinematic chains
// may be used"), on the stacked joints of up to two arms, e.g. YuMi's left and right arm (the
// screwing skill's chains a and b: one arm held still in the world, the other moved relative
// to it).
//
// Each chain is W -> O1 -> F1 -> F2 -> O2 -> W as in itasc.h, with O1 either fixed (or moving
// with a known motion, chi_k) in the world or the flange of one arm, and O2 the flange of
// another arm. Its feature coordinates chi_f (x, y, z, phi, theta, psi of F2 relative to F1)
// are solved per chain (3.31)-(3.34); a chain's outputs are a chosen subset of them (C_f a
// selection of rows, C_q = 0), and the outputs of all chains are stacked:
//   A qd = yd + B_k chi_k'                                                             (3.9)
// with A (m x n) the stacked J_f^-1 J_q of the chains, n the stacked joints. The joint
// velocities (or accelerations) come from the damped, weighted least-squares solution
//   x = argmin |A x - b|^2_Wy + lambda |x|^2_M
// which for lambda -> 0 is the weighted pseudoinverse (3.20) (minimum |x|_M among the exact
// solutions) when the outputs do not over-constrain the joints, and the Wy-weighted
// least-squares solution when they do (more independent outputs than joints or conflicting
// chains). The acceleration level, the Tustin integration, the self-motion damping and the
// scalar task controllers are those of ItascController; uncertainty coordinates (chi_u) and
// orientation targets are not offered here (ItascController only). The tick allocates
// nothing (fixed maximum sizes).

#include <Eigen/Cholesky>
#include <array>
#include <vector>

#include "backend/control/itasc.h"

namespace fc {

inline constexpr int kMaxMultiArms = 2;
inline constexpr int kMaxMultiDof = kMaxMultiArms * kMaxArmDof;
inline constexpr int kMaxChains = 3;
inline constexpr int kMaxOutputs = 6 * kMaxChains;

using MultiVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMultiDof, 1>;
using OutputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxOutputs, 1>;
using MultiMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxOutputs, kMaxMultiDof>;

// One arm of the stacked joint vector; the model and chain must outlive the controller.
struct MultiArm {
  const RobotModel* robot = nullptr;
  const ArmChain* chain = nullptr;
  Isometry3 X_WB = Isometry3::Identity();  // the robot's base in the world
};

struct ChainSpec {
  // o1: base_arm < 0 puts it in the world at X_WO1 (moving with V_WO1_W, A_WO1_W: chi_k);
  // otherwise o1 is the flange of arm base_arm and X_WO1 is not used.
  int base_arm = -1;
  Isometry3 X_WO1 = Isometry3::Identity();
  Vector6 V_WO1_W = Vector6::Zero();         // [v of O1's origin; w], in W [m/s; rad/s]
  Vector6 A_WO1_W = Vector6::Zero();         // d/dt V_WO1_W [m/s^2; rad/s^2]
  Isometry3 X_O1F1 = Isometry3::Identity();  // f1 on o1 (on the base arm's flange E)
  int tip_arm = 0;                           // o2 is this arm's flange
  Isometry3 X_EF2 = Isometry3::Identity();   // f2 on the tip arm's flange
  // Which feature coordinates are outputs (the rows of the selection C_f), in chi_f order.
  std::array<bool, 6> outputs = {true, true, true, true, true, true};
};

// The damped weighted least-squares solve above: x = M^-1/2 z with z minimising
// |Wy^1/2 (A M^-1/2 z - b)|^2 + lambda |z|^2, via the smaller of the two normal equations
// (m <= n: z = As^T (As As^T + lambda I)^-1 bs; m > n: z = (As^T As + lambda I)^-1 As^T bs),
// with As = Wy^1/2 A M^-1/2, bs = Wy^1/2 b. w_joint: diagonal of M (> 0), w_out: diagonal of
// Wy (> 0). Compute factors once per A, Solve then takes any b; refine adds one step of
// iterative refinement towards the undamped solution (the damping's relative bias squared
// far from singularities, at most twice the damped solution near them). Allocates nothing.
class WeightedDampedSolver {
 public:
  static constexpr int kMaxSquare = kMaxOutputs > kMaxMultiDof ? kMaxOutputs : kMaxMultiDof;
  using SquareMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSquare, kMaxSquare>;

  void Compute(const MultiMatrix& A, const MultiVector& w_joint, const OutputVector& w_out,
               double lambda);
  void Solve(const OutputVector& b, bool refine, MultiVector* x) const;

 private:
  int m_ = 0, n_ = 0;
  double lambda_ = 0.0;
  MultiVector s_;
  OutputVector r_;
  MultiMatrix As_;
  Eigen::LDLT<SquareMatrix> ldlt_;
};
void WeightedDampedSolve(const MultiMatrix& A, const OutputVector& b, const MultiVector& w_joint,
                         const OutputVector& w_out, double lambda, bool refine, MultiVector* x);

class MultiChainItasc {
 public:
  // The arms whose joints are stacked in this order, q = [q_arm0; q_arm1].
  explicit MultiChainItasc(const std::vector<MultiArm>& arms);

  // Adds a chain; its outputs are appended to the stacked outputs. Returns its index. Set
  // up the chains before Reset (throws InternalError on a bad spec or too many outputs).
  int AddChain(const ChainSpec& spec);
  int num_chains() const { return num_chains_; }
  int num_outputs() const { return num_outputs_; }
  int ndof() const { return ndof_; }
  int joint_offset(int arm) const { return offset_[arm]; }
  // The stacked output index of feature coordinate `coordinate` of `chain`, -1 when it is
  // not an output.
  int output_index(int chain, int coordinate) const;
  const ChainSpec& chain(int c) const { return chains_[c].spec; }

  void SetLevel(ControlLevel level);  // bumpless, as ItascController::SetLevel
  ControlLevel level() const { return level_; }
  void SetJointWeights(const MultiVector& w);           // M of (3.20), diagonal; default identity
  void SetOutputWeights(const OutputVector& w);         // Wy (over-constrained); default identity
  void SetDamping(double lambda) { lambda_ = lambda; }  // default 1e-6
  void SetNullSpaceDamping(double k) { k_null_ = k; }   // acceleration level, default 10 1/s
  // chi_k of a chain with o1 in the world: the present pose, velocity and acceleration.
  void SetObjectMotion(int chain, const Isometry3& X_WO1, const Vector6& V_WO1_W,
                       const Vector6& A_WO1_W = Vector6::Zero());
  // The wrench on the robot side at a sensor S on the chain's tip arm (F_S_S, in S) and the
  // sensor's pose, for the chain's F_y (3.35)-(3.36); zero unless set.
  void SetWrench(int chain, const Vector6& F_S_S, const Isometry3& X_WS);

  // Hand-over: starts integrating from q_ref with zero velocity, solves every chain's chi_f
  // from the measured q and holds every output at its present value.
  void Reset(const MultiVector& q_meas, const MultiVector& q_ref);
  void SetConstraint(int output, const ConstraintSpec6& spec);  // bumpless
  const ConstraintSpec6& constraint(int output) const { return ctrl_[output].spec(); }

  // One control sample of length h; q, qd: the measured stacked joints.
  void Tick(const MultiVector& q, const MultiVector& qd, double h);

  const MultiVector& q_ref() const { return q_ref_; }
  const MultiVector& qd_ref() const { return qd_ref_; }
  const MultiVector& qdd_ref() const { return qdd_ref_; }
  const OutputVector& y() const { return y_; }                 // stacked outputs
  const OutputVector& yd() const { return yd_; }               // measured (3.9)
  const OutputVector& yd_desired() const { return yd_d0_; }    // (3.10)
  const OutputVector& ydd_desired() const { return ydd_d0_; }  // (3.16)
  const OutputVector& F_y() const { return F_y_; }             // (3.36)
  const MultiMatrix& A() const { return A_; }
  const Vector6& chi_f(int chain) const { return chains_[chain].chi; }  // all six
  double loop_closure_error(int chain) const { return chains_[chain].closure_error; }

 private:
  struct Chain {
    ChainSpec spec;
    int first_output = 0;
    int n_outputs = 0;
    std::array<int, 6> coordinate{};  // feature coordinate of each of the chain's outputs
    Vector6 chi = Vector6::Zero();
    double closure_error = 0.0;
    Vector6 F_S_S = Vector6::Zero();
    Isometry3 X_WS = Isometry3::Identity();
    Matrix6 B_k = Matrix6::Zero(), B_k_prev = Matrix6::Zero();
  };
  // Kinematics of every chain at q: chi_f (model update), A, measured yd, the feed-forward
  // velocity B_k chi_k' (yd_ff_) and its derivative (ydd_ff_, h: the sample), F_y.
  void Evaluate(const MultiVector& q, const MultiVector& qd, double h, bool init_chi);

  std::array<MultiArm, kMaxMultiArms> arms_{};
  std::array<int, kMaxMultiArms> offset_{};
  int num_arms_ = 0;
  int ndof_ = 0;
  std::array<Chain, kMaxChains> chains_{};
  int num_chains_ = 0;
  int num_outputs_ = 0;
  ControlLevel level_ = ControlLevel::kVelocity;
  double lambda_ = 1e-6;
  double k_null_ = 10.0;
  MultiVector w_;
  OutputVector w_out_;
  MultiVector q_ref_, qd_ref_, qdd_ref_, qdd_prev_;
  OutputVector y_, yd_, yd_d0_, ydd_d0_, F_y_, yd_ff_, ydd_ff_;
  std::array<OutputController, kMaxOutputs> ctrl_;
  bool have_prev_ = false;
  // scratch (fixed size: no allocation in Tick)
  MultiMatrix A_, A_prev_;
  ArmJacobian J_arm_;
  WeightedDampedSolver solver_;
};

}  // namespace fc
