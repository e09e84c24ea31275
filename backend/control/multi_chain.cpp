#include "backend/control/multi_chain.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "station/errors.h"

namespace fc {
namespace {

using SquareMatrix = WeightedDampedSolver::SquareMatrix;
using SquareVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, WeightedDampedSolver::kMaxSquare, 1>;
using ChainMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxMultiDof>;

bool NonZero(const Vector6& v) { return (v.array() != 0.0).any(); }

}  // namespace

void WeightedDampedSolver::Compute(const MultiMatrix& A, const MultiVector& w_joint,
                                   const OutputVector& w_out, double lambda) {
  m_ = static_cast<int>(A.rows());
  n_ = static_cast<int>(A.cols());
  FC_DEMAND(w_joint.size() == n_ && w_out.size() == m_ && lambda >= 0.0);
  lambda_ = lambda;
  s_ = w_joint.cwiseInverse().cwiseSqrt();  // M^-1/2
  r_ = w_out.cwiseSqrt();                   // Wy^1/2
  As_.noalias() = r_.asDiagonal() * A * s_.asDiagonal();
  SquareMatrix G;
  if (m_ <= n_) {
    G.noalias() = As_ * As_.transpose();  // (3.20) with damping
  } else {
    G.noalias() = As_.transpose() * As_;  // damped least squares
  }
  G.diagonal().array() += lambda;
  ldlt_.compute(G);
}

void WeightedDampedSolver::Solve(const OutputVector& b, bool refine, MultiVector* x) const {
  FC_DEMAND(b.size() == m_);
  x->setZero(n_);
  if (m_ == 0 || n_ == 0) return;
  const OutputVector bs = r_.cwiseProduct(b);
  MultiVector z;
  if (m_ <= n_) {
    // z = As^T (As As^T + lambda I)^-1 bs
    SquareVector y = ldlt_.solve(bs);
    if (refine) y += ldlt_.solve(lambda_ * y);
    z.noalias() = As_.transpose() * y;
  } else {
    // z = (As^T As + lambda I)^-1 As^T bs
    SquareVector Atb;
    Atb.noalias() = As_.transpose() * bs;
    SquareVector zz = ldlt_.solve(Atb);
    if (refine) zz += ldlt_.solve(lambda_ * zz);
    z = zz;
  }
  *x = s_.cwiseProduct(z);
}

void WeightedDampedSolve(const MultiMatrix& A, const OutputVector& b, const MultiVector& w_joint,
                         const OutputVector& w_out, double lambda, bool refine, MultiVector* x) {
  WeightedDampedSolver solver;
  solver.Compute(A, w_joint, w_out, lambda);
  solver.Solve(b, refine, x);
}

MultiChainItasc::MultiChainItasc(const std::vector<MultiArm>& arms) {
  FC_DEMAND(!arms.empty() && static_cast<int>(arms.size()) <= kMaxMultiArms);
  for (const MultiArm& a : arms) {
    FC_DEMAND(a.robot != nullptr && a.chain != nullptr);
    offset_[num_arms_] = ndof_;
    arms_[num_arms_++] = a;
    ndof_ += a.chain->ndof;
  }
  FC_DEMAND(ndof_ <= kMaxMultiDof);
  w_ = MultiVector::Ones(ndof_);
  q_ref_ = MultiVector::Zero(ndof_);
  qd_ref_ = MultiVector::Zero(ndof_);
  qdd_ref_ = MultiVector::Zero(ndof_);
  qdd_prev_ = MultiVector::Zero(ndof_);
  A_ = MultiMatrix::Zero(0, ndof_);
  A_prev_ = A_;
}

int MultiChainItasc::AddChain(const ChainSpec& spec) {
  FC_DEMAND(num_chains_ < kMaxChains);
  FC_DEMAND(spec.tip_arm >= 0 && spec.tip_arm < num_arms_);
  FC_DEMAND(spec.base_arm >= -1 && spec.base_arm < num_arms_ && spec.base_arm != spec.tip_arm);
  Chain& c = chains_[num_chains_];
  c = Chain{};
  c.spec = spec;
  c.first_output = num_outputs_;
  for (int j = 0; j < 6; ++j)
    if (spec.outputs[j]) c.coordinate[c.n_outputs++] = j;
  FC_DEMAND(num_outputs_ + c.n_outputs <= kMaxOutputs);
  num_outputs_ += c.n_outputs;
  const int m = num_outputs_;
  for (OutputVector* v : {&y_, &yd_, &yd_d0_, &ydd_d0_, &F_y_, &yd_ff_, &ydd_ff_}) v->setZero(m);
  w_out_ = OutputVector::Ones(m);
  A_ = MultiMatrix::Zero(m, ndof_);
  A_prev_ = A_;
  have_prev_ = false;
  return num_chains_++;
}

int MultiChainItasc::output_index(int chain, int coordinate) const {
  FC_DEMAND(chain >= 0 && chain < num_chains_ && coordinate >= 0 && coordinate < 6);
  const Chain& c = chains_[chain];
  for (int k = 0; k < c.n_outputs; ++k)
    if (c.coordinate[k] == coordinate) return c.first_output + k;
  return -1;
}

void MultiChainItasc::SetLevel(ControlLevel level) {
  if (level == level_) return;
  level_ = level;
  for (int i = 0; i < num_outputs_; ++i) ctrl_[i].Reset(yd_[i]);
  have_prev_ = false;
  qdd_ref_.setZero();
  qdd_prev_.setZero();
}

void MultiChainItasc::SetJointWeights(const MultiVector& w) {
  FC_DEMAND(w.size() == ndof_ && (w.array() > 0.0).all());
  w_ = w;
}

void MultiChainItasc::SetOutputWeights(const OutputVector& w) {
  FC_DEMAND(w.size() == num_outputs_ && (w.array() > 0.0).all());
  w_out_ = w;
}

void MultiChainItasc::SetObjectMotion(int chain, const Isometry3& X_WO1, const Vector6& V_WO1_W,
                                      const Vector6& A_WO1_W) {
  FC_DEMAND(chain >= 0 && chain < num_chains_ && chains_[chain].spec.base_arm < 0);
  ChainSpec& s = chains_[chain].spec;
  s.X_WO1 = X_WO1;
  s.V_WO1_W = V_WO1_W;
  s.A_WO1_W = A_WO1_W;
}

void MultiChainItasc::SetWrench(int chain, const Vector6& F_S_S, const Isometry3& X_WS) {
  FC_DEMAND(chain >= 0 && chain < num_chains_);
  chains_[chain].F_S_S = F_S_S;
  chains_[chain].X_WS = X_WS;
}

void MultiChainItasc::Evaluate(const MultiVector& q, const MultiVector& qd, double h,
                               bool init_chi) {
  FC_DEMAND(q.size() == ndof_ && qd.size() == ndof_);
  const bool fd = level_ == ControlLevel::kAcceleration && have_prev_;
  for (int ci = 0; ci < num_chains_; ++ci) {
    Chain& c = chains_[ci];
    const ChainSpec& s = c.spec;
    // f1 in the world and, on an arm, the Jacobian of its origin's twist (in W).
    Isometry3 X_WF1 = s.X_WO1 * s.X_O1F1;
    ArmJacobian J_WF1;
    if (s.base_arm >= 0) {
      const MultiArm& a = arms_[s.base_arm];
      const ArmVector q_a = q.segment(offset_[s.base_arm], a.chain->ndof);
      Isometry3 X_BF1;
      ArmJacobianAt(*a.robot, *a.chain, q_a, s.X_O1F1, &J_arm_, &X_BF1);
      X_WF1 = a.X_WB * X_BF1;
      J_WF1.noalias() = BlockRotation(a.X_WB.linear()) * J_arm_;
    }
    const MultiArm& t = arms_[s.tip_arm];
    const ArmVector q_t = q.segment(offset_[s.tip_arm], t.chain->ndof);
    Isometry3 X_BF2;
    ArmJacobianAt(*t.robot, *t.chain, q_t, s.X_EF2, &J_arm_, &X_BF2);
    const Isometry3 X_WF2 = t.X_WB * X_BF2;
    const Isometry3 X_F1W = X_WF1.inverse();
    const Matrix6 R_F1W = BlockRotation(X_F1W.linear());

    // Model update (3.31)-(3.34).
    const Isometry3 X_F1F2 = X_F1W * X_WF2;
    if (init_chi) {
      c.chi.head<3>() = X_F1F2.translation();
      c.chi.tail<3>() = RotationToEulerXyz(X_F1F2.linear());
    }
    SolveFeatureCoordinates(X_F1F2, &c.chi, &c.closure_error);
    const Matrix6 J_f = FeatureJacobian(c.chi);
    const Eigen::PartialPivLU<Matrix6> J_f_lu(J_f);

    // The twist of F2 relative to F1, in F1: R_F1W (T_F2 - P(p_WF2 - p_WF1) T_F1), (3.7).
    ChainMatrix J_q = ChainMatrix::Zero(6, ndof_);
    J_q.middleCols(offset_[s.tip_arm], t.chain->ndof).noalias() =
        R_F1W * BlockRotation(t.X_WB.linear()) * J_arm_;
    if (s.base_arm >= 0) {
      J_q.middleCols(offset_[s.base_arm], arms_[s.base_arm].chain->ndof).noalias() -=
          R_F1W * TwistShift(X_WF2.translation() - X_WF1.translation()) * J_WF1;
    }
    ChainMatrix A_c;
    A_c.noalias() = J_f_lu.solve(J_q);  // (3.9), A = J_f^-1 J_q
    Vector6 yd_c = A_c * qd;
    // chi_k of o1 in the world: B_k = J_f^-1 R_F1W P(p_WF2 - p_WO1), (3.9).
    Vector6 ff = Vector6::Zero(), ffd = Vector6::Zero();
    if (s.base_arm < 0) {
      c.B_k.noalias() =
          J_f_lu.solve(R_F1W * TwistShift(X_WF2.translation() - s.X_WO1.translation()));
      if (NonZero(s.V_WO1_W) || NonZero(s.A_WO1_W)) {
        ff.noalias() = c.B_k * s.V_WO1_W;
        ffd.noalias() = c.B_k * s.A_WO1_W;  // B_k chi_k'' + B_k' chi_k' (3.17)
        if (fd) ffd.noalias() += (c.B_k - c.B_k_prev) * s.V_WO1_W / h;
        yd_c -= ff;
      }
      c.B_k_prev = c.B_k;
    }
    // (3.35)-(3.36): F_f = J_f^T F at F2 in F1; with C_f a selection, C_f^+T F_f picks rows.
    const Matrix3 R_F1S = X_F1W.linear() * c.X_WS.linear();
    const Vector3 f_F1 = R_F1S * c.F_S_S.head<3>();
    const Vector3 p_F2S_F1 = X_F1W.linear() * (c.X_WS.translation() - X_WF2.translation());
    Vector6 F_F2_F1;
    F_F2_F1 << f_F1, R_F1S * c.F_S_S.tail<3>() + p_F2S_F1.cross(f_F1);
    const Vector6 F_f = J_f.transpose() * F_F2_F1;

    for (int k = 0; k < c.n_outputs; ++k) {
      const int j = c.coordinate[k];
      const int row = c.first_output + k;
      A_.row(row) = A_c.row(j);
      y_[row] = c.chi[j];
      yd_[row] = yd_c[j];
      yd_ff_[row] = ff[j];
      ydd_ff_[row] = ffd[j];
      F_y_[row] = F_f[j];
    }
  }
}

void MultiChainItasc::Reset(const MultiVector& q_meas, const MultiVector& q_ref) {
  FC_DEMAND(q_ref.size() == ndof_);
  q_ref_ = q_ref;
  qd_ref_.setZero();
  qdd_ref_.setZero();
  qdd_prev_.setZero();
  have_prev_ = false;
  Evaluate(q_meas, MultiVector::Zero(ndof_), 0.0, true);
  for (int i = 0; i < num_outputs_; ++i) {
    ctrl_[i].Reset(0.0);
    ConstraintSpec6 hold;
    hold.type = ConstraintType::kPosition;
    hold.y_ref = y_[i];
    ctrl_[i].Configure(hold);
  }
  yd_.setZero();
  yd_d0_.setZero();
  ydd_d0_.setZero();
}

void MultiChainItasc::SetConstraint(int output, const ConstraintSpec6& spec) {
  FC_DEMAND(output >= 0 && output < num_outputs_);
  ctrl_[output].Configure(spec);
}

void MultiChainItasc::Tick(const MultiVector& q, const MultiVector& qd, double h) {
  FC_DEMAND(h > 0.0);
  Evaluate(q, qd, h, false);
  const int m = num_outputs_;
  if (level_ == ControlLevel::kVelocity) {
    // (3.10), then (3.11): A qd = yd_d^0 + B_k chi_k'.
    for (int i = 0; i < m; ++i) yd_d0_[i] = ctrl_[i].Update(y_[i], F_y_[i], h);
    solver_.Compute(A_, w_, w_out_, lambda_);
    solver_.Solve(yd_d0_ + yd_ff_, false, &qd_ref_);
    q_ref_ += qd_ref_ * h;
    return;
  }
  // (3.16), then (3.17): A qdd = ydd_d^0 - A' qd + B_k' chi_k' + B_k chi_k''.
  for (int i = 0; i < m; ++i) {
    ydd_d0_[i] = ctrl_[i].UpdateAcceleration(y_[i], yd_[i], F_y_[i], h);
    yd_d0_[i] = ctrl_[i].output();
  }
  OutputVector rhs = ydd_d0_ + ydd_ff_;
  if (have_prev_) rhs.noalias() -= (A_ - A_prev_) * qd / h;
  // The solution closest to qdd0 = -k qd_self, the reference's self-motion damped (see
  // ItascController), with one refinement step against the damping's bias.
  solver_.Compute(A_, w_, w_out_, lambda_);
  MultiVector qd_out;
  solver_.Solve(A_ * qd_ref_, true, &qd_out);
  const MultiVector qdd0 = -k_null_ * (qd_ref_ - qd_out);
  solver_.Solve(rhs - A_ * qdd0, true, &qdd_ref_);
  qdd_ref_ += qdd0;
  // (3.19)
  const MultiVector qd_next = qd_ref_ + 0.5 * h * (qdd_ref_ + qdd_prev_);
  q_ref_ += 0.5 * h * (qd_next + qd_ref_);
  qd_ref_ = qd_next;
  qdd_prev_ = qdd_ref_;
  A_prev_ = A_;
  have_prev_ = true;
}

}  // namespace fc
