#include "ooe/sim/trajectory.h"

#include <ceres/ceres.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "ooe/common/geometry.h"
#include "ooe/common/status.h"

namespace ooe::sim {

Trajectory::~Trajectory() = default;

namespace {

constexpr double kDuplicateEps = 1e-9;
constexpr double kLimitMargin = 0.995;  // Min-snap peaks are scaled to 99.5 % of each limit.

void validateInputs(const VehicleConfig& config, const std::vector<Waypoint>& path) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("trajectory: vehicle." + why);
  if (path.empty()) throw InputError("trajectory: empty path");
  for (size_t i = 0; i < path.size(); ++i)
    if (!path[i].position.allFinite() || !std::isfinite(path[i].yaw_rad))
      throw InputError("trajectory: waypoint " + std::to_string(i) + " is not finite");
}

// Drops consecutive duplicates; yaw is unwrapped so each step turns the short way.
struct CleanPath {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> yaws;  // Unwrapped.
};

CleanPath cleanPath(const std::vector<Waypoint>& path) {
  CleanPath c;
  c.positions.push_back(path[0].position);
  c.yaws.push_back(path[0].yaw_rad);
  for (size_t i = 1; i < path.size(); ++i) {
    const double dyaw = wrapAngle(path[i].yaw_rad - c.yaws.back());
    if ((path[i].position - c.positions.back()).norm() < kDuplicateEps &&
        std::abs(dyaw) < kDuplicateEps)
      continue;
    c.positions.push_back(path[i].position);
    c.yaws.push_back(c.yaws.back() + dyaw);
  }
  return c;
}

// ---------------------------------------------------------------- trapezoidal

struct TrapSegment {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  // Unit direction (zero for a pure turn).
  double length = 0, a = 1, v_peak = 0, t_acc = 0, t_pos = 0;  // Unscaled speed profile.
  double yaw0 = 0, dyaw = 0;
  double duration = 0, scale = 1;  // scale = t_pos / duration (<= 1).
  double start_time = 0;
};

TrapSegment makeTrapSegment(const VehicleConfig& c, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& p1, double yaw0, double yaw1) {
  TrapSegment s;
  s.p0 = p0;
  s.length = (p1 - p0).norm();
  s.u = s.length > 0 ? Eigen::Vector3d((p1 - p0) / s.length) : Eigen::Vector3d::Zero();
  s.a = c.a_max_m_s2;
  if (s.length >= c.v_max_m_s * c.v_max_m_s / c.a_max_m_s2) {
    s.v_peak = c.v_max_m_s;
    s.t_acc = c.v_max_m_s / c.a_max_m_s2;
    s.t_pos = s.length / c.v_max_m_s + s.t_acc;
  } else {  // Triangular: never reaches v_max.
    s.t_acc = std::sqrt(s.length / c.a_max_m_s2);
    s.v_peak = c.a_max_m_s2 * s.t_acc;
    s.t_pos = 2 * s.t_acc;
  }
  s.yaw0 = yaw0;
  s.dyaw = yaw1 - yaw0;
  s.duration = std::max(s.t_pos, std::abs(s.dyaw) / c.yaw_rate_max_rad_s);
  s.scale = s.duration > 0 ? s.t_pos / s.duration : 1.0;
  return s;
}

VehicleState sampleTrap(const TrapSegment& s, double t) {
  VehicleState st;
  const double tau = std::clamp(t, 0.0, s.duration) * s.scale;  // Time on the unscaled profile.
  double d = 0, v = 0, acc = 0;
  if (s.length > 0) {
    if (tau < s.t_acc) {
      d = 0.5 * s.a * tau * tau;
      v = s.a * tau;
      acc = s.a;
    } else if (tau <= s.t_pos - s.t_acc) {
      d = 0.5 * s.a * s.t_acc * s.t_acc + s.v_peak * (tau - s.t_acc);
      v = s.v_peak;
    } else {
      const double r = std::max(0.0, s.t_pos - tau);
      d = s.length - 0.5 * s.a * r * r;
      v = s.a * r;
      acc = -s.a;
    }
    if (t >= s.duration) {
      d = s.length;
      v = acc = 0;
    }
  }
  st.position = s.p0 + d * s.u;
  st.velocity = (v * s.scale) * s.u;
  st.acceleration = (acc * s.scale * s.scale) * s.u;
  const double f = s.duration > 0 ? std::clamp(t / s.duration, 0.0, 1.0) : 1.0;
  st.yaw_rad = wrapAngle(s.yaw0 + f * s.dyaw);
  st.yaw_rate_rad_s = (s.duration > 0 && t < s.duration) ? s.dyaw / s.duration : 0.0;
  return st;
}

class TrapezoidalTrajectory : public Trajectory {
 public:
  TrapezoidalTrajectory(std::vector<TrapSegment> segments, Waypoint start)
      : segments_(std::move(segments)), start_(start) {
    double t = 0;
    for (auto& s : segments_) {
      s.start_time = t;
      t += s.duration;
    }
    duration_ = t;
  }
  double duration_s() const override { return duration_; }
  VehicleState sample(double t_s) const override {
    const double t = std::clamp(t_s, 0.0, duration_);
    VehicleState st;
    if (segments_.empty()) {
      st.position = start_.position;
      st.yaw_rad = wrapAngle(start_.yaw_rad);
    } else {
      // Last segment starting at or before t.
      size_t i = 0;
      while (i + 1 < segments_.size() && segments_[i + 1].start_time <= t) ++i;
      st = sampleTrap(segments_[i], t - segments_[i].start_time);
    }
    st.time_s = t;
    return st;
  }

 private:
  std::vector<TrapSegment> segments_;
  Waypoint start_;
  double duration_ = 0;
};

// ---------------------------------------------------------------- min-snap

constexpr int kCoeffs = 10;  // Degree 9: rest-to-rest snap-optimal segments are determined.
constexpr int kDims = 4;     // x, y, z, unwrapped yaw.
using SegmentCoeffs = Eigen::Matrix<double, kCoeffs, kDims>;  // In normalised time tau in [0, 1].

double fallingFactorial(int k, int r) {  // k! / (k - r)!
  double f = 1;
  for (int j = 0; j < r; ++j) f *= (k - j);
  return f;
}

// Value of the r-th tau-derivative of each basis monomial at tau.
Eigen::Matrix<double, 1, kCoeffs> basisRow(int r, double tau) {
  Eigen::Matrix<double, 1, kCoeffs> row = Eigen::Matrix<double, 1, kCoeffs>::Zero();
  double power = 1;  // tau^(k - r)
  for (int k = r; k < kCoeffs; ++k) {
    row[k] = fallingFactorial(k, r) * power;
    power *= tau;
  }
  return row;
}

// Snap cost in tau for one segment: int_0^1 (d^4 p / d tau^4)^2 = c^T Q c.
Eigen::Matrix<double, kCoeffs, kCoeffs> snapCostTau() {
  Eigen::Matrix<double, kCoeffs, kCoeffs> Q = Eigen::Matrix<double, kCoeffs, kCoeffs>::Zero();
  for (int j = 4; j < kCoeffs; ++j)
    for (int k = 4; k < kCoeffs; ++k)
      Q(j, k) = fallingFactorial(j, 4) * fallingFactorial(k, 4) / (j + k - 7);
  return Q;
}

// Solves the equality-constrained min-snap QP (Richter et al. 2013) for given segment times:
// positions fixed at every knot, derivatives 1-4 zero at both ends, derivatives 1-6 continuous at
// interior knots. Returns false when the KKT system is singular or the result is not finite.
bool solveMinSnap(const std::vector<Eigen::Matrix<double, 1, kDims>>& knots,
                  const std::vector<double>& T, const Eigen::Matrix<double, 1, kDims>& weights,
                  std::vector<SegmentCoeffs>* coeffs, double* cost) {
  const int n = static_cast<int>(T.size());
  const int nv = kCoeffs * n;
  const int nc = 2 * n + 8 + 6 * (n - 1);
  static const Eigen::Matrix<double, kCoeffs, kCoeffs> Q_tau = snapCostTau();
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv);
  double t_min = *std::min_element(T.begin(), T.end());
  for (int i = 0; i < n; ++i)  // Physical cost T_i^-7 * Q_tau, normalised by t_min^-7.
    H.block<kCoeffs, kCoeffs>(kCoeffs * i, kCoeffs * i) = Q_tau * std::pow(t_min / T[i], 7);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nc, nv);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(nc, kDims);
  int row = 0;
  for (int i = 0; i < n; ++i) {
    A.block<1, kCoeffs>(row, kCoeffs * i) = basisRow(0, 0.0);
    b.row(row++) = knots[i];
    A.block<1, kCoeffs>(row, kCoeffs * i) = basisRow(0, 1.0);
    b.row(row++) = knots[i + 1];
  }
  for (int r = 1; r <= 4; ++r) {
    A.block<1, kCoeffs>(row++, 0) = basisRow(r, 0.0);
    A.block<1, kCoeffs>(row++, kCoeffs * (n - 1)) = basisRow(r, 1.0);
  }
  for (int i = 0; i + 1 < n; ++i) {
    for (int r = 1; r <= 6; ++r) {  // T_i^r * (d^r/dt^r): end of i equals start of i + 1.
      A.block<1, kCoeffs>(row, kCoeffs * i) = basisRow(r, 1.0);
      A.block<1, kCoeffs>(row, kCoeffs * (i + 1)) =
          -std::pow(T[i] / T[i + 1], r) * basisRow(r, 0.0);
      ++row;
    }
  }
  for (int r = 0; r < nc; ++r) {  // Row equilibration.
    const double s = A.row(r).cwiseAbs().maxCoeff();
    A.row(r) /= s;
    b.row(r) /= s;
  }
  const double h_scale = 1.0 / std::max(1e-300, H.cwiseAbs().maxCoeff());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + nc, nv + nc);
  K.topLeftCorner(nv, nv) = 2.0 * h_scale * H;
  K.topRightCorner(nv, nc) = A.transpose();
  K.bottomLeftCorner(nc, nv) = A;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nv + nc, kDims);
  rhs.bottomRows(nc) = b;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
  const Eigen::MatrixXd x = lu.solve(rhs);
  if (!x.allFinite()) return false;
  if ((K * x - rhs).cwiseAbs().maxCoeff() > 1e-6 * (1.0 + rhs.cwiseAbs().maxCoeff())) return false;
  coeffs->resize(n);
  double J = 0;
  for (int i = 0; i < n; ++i) {
    (*coeffs)[i] = x.block<kCoeffs, kDims>(kCoeffs * i, 0);
    for (int d = 0; d < kDims; ++d) {
      const auto c = (*coeffs)[i].col(d);
      J += weights[d] * c.dot(Q_tau * c) / std::pow(T[i], 7);
    }
  }
  *cost = J;
  return true;
}

struct PolyState {
  Eigen::Matrix<double, 1, kDims> p, v, a;
};

PolyState evalSegment(const SegmentCoeffs& c, double T, double tau) {
  PolyState s;
  s.p = basisRow(0, tau) * c;
  s.v = basisRow(1, tau) * c / T;
  s.a = basisRow(2, tau) * c / (T * T);
  return s;
}

// Largest ratio of a state to its limit over samples of every segment: speed / v_max,
// sqrt(|acc| / a_max), |yaw rate| / yaw_rate_max. Scaling all times by this ratio makes the
// trajectory meet every limit with equality at the binding one.
double peakLimitRatio(const std::vector<SegmentCoeffs>& coeffs, const std::vector<double>& T,
                      const VehicleConfig& c, int samples_per_segment) {
  // Basis rows of the first two derivatives on the sample grid, shared by all segments.
  Eigen::MatrixXd B1(samples_per_segment + 1, kCoeffs), B2(samples_per_segment + 1, kCoeffs);
  for (int j = 0; j <= samples_per_segment; ++j) {
    const double tau = static_cast<double>(j) / samples_per_segment;
    B1.row(j) = basisRow(1, tau);
    B2.row(j) = basisRow(2, tau);
  }
  double v2 = 0, a2 = 0, w = 0;  // Peaks of |v|^2, |a|^2 / scale, |yaw rate|.
  for (size_t i = 0; i < T.size(); ++i) {
    const Eigen::MatrixXd V = B1 * coeffs[i] / T[i];
    const Eigen::MatrixXd A = B2 * coeffs[i] / (T[i] * T[i]);
    v2 = std::max(v2, V.leftCols<3>().rowwise().squaredNorm().maxCoeff());
    a2 = std::max(a2, A.leftCols<3>().rowwise().squaredNorm().maxCoeff());
    w = std::max(w, V.col(3).cwiseAbs().maxCoeff());
  }
  return std::max({std::sqrt(v2) / c.v_max_m_s, std::sqrt(std::sqrt(a2) / c.a_max_m_s2),
                   w / c.yaw_rate_max_rad_s});
}

class MinSnapTrajectory : public Trajectory {
 public:
  MinSnapTrajectory(std::vector<SegmentCoeffs> coeffs, std::vector<double> T)
      : coeffs_(std::move(coeffs)), T_(std::move(T)) {
    double t = 0;
    for (double Ti : T_) {
      start_.push_back(t);
      t += Ti;
    }
    duration_ = t;
  }
  double duration_s() const override { return duration_; }
  VehicleState sample(double t_s) const override {
    const double t = std::clamp(t_s, 0.0, duration_);
    const size_t i = std::upper_bound(start_.begin(), start_.end(), t) - start_.begin() - 1;
    const double tau = std::clamp((t - start_[i]) / T_[i], 0.0, 1.0);
    const PolyState s = evalSegment(coeffs_[i], T_[i], tau);
    VehicleState st;
    st.time_s = t;
    st.position = s.p.head<3>().transpose();
    st.velocity = s.v.head<3>().transpose();
    st.acceleration = s.a.head<3>().transpose();
    st.yaw_rad = wrapAngle(s.p[3]);
    st.yaw_rate_rad_s = s.v[3];
    if (t >= duration_) {  // Exactly at rest at the end knot.
      st.velocity.setZero();
      st.acceleration.setZero();
      st.yaw_rate_rad_s = 0;
    }
    return st;
  }

 private:
  std::vector<SegmentCoeffs> coeffs_;
  std::vector<double> T_, start_;
  double duration_ = 0;
};

// Ceres objective over theta_i = log T_i: the total duration after scaling the times to meet the
// limits, i.e. the flight time of the min-snap polynomial with that time allocation. It is
// scale-invariant in T, so a small prior on mean(theta) fixes the free direction.
class TimeAllocationCost : public ceres::FirstOrderFunction {
 public:
  TimeAllocationCost(const std::vector<Eigen::Matrix<double, 1, kDims>>& knots,
                     const Eigen::Matrix<double, 1, kDims>& weights, const VehicleConfig& config,
                     double theta_mean0)
      : knots_(knots), weights_(weights), config_(config), theta_mean0_(theta_mean0) {}

  double value(const double* theta) const {
    const int n = NumParameters();
    std::vector<double> T(n);
    double mean = 0;
    for (int i = 0; i < n; ++i) {
      T[i] = std::exp(std::clamp(theta[i], -20.0, 20.0));
      mean += theta[i] / n;
    }
    std::vector<SegmentCoeffs> coeffs;
    double J = 0;
    if (!solveMinSnap(knots_, T, weights_, &coeffs, &J)) return 1e12;
    const double k = peakLimitRatio(coeffs, T, config_, 16);
    double total = 0;
    for (double Ti : T) total += Ti;
    return k * total + 1e-3 * (mean - theta_mean0_) * (mean - theta_mean0_);
  }

  bool Evaluate(const double* theta, double* cost, double* gradient) const override {
    *cost = value(theta);
    if (!std::isfinite(*cost)) return false;
    if (gradient != nullptr) {
      const int n = NumParameters();
      std::vector<double> x(theta, theta + n);
      constexpr double h = 1e-4;
      for (int i = 0; i < n; ++i) {
        x[i] = theta[i] + h;
        const double fp = value(x.data());
        x[i] = theta[i] - h;
        const double fm = value(x.data());
        x[i] = theta[i];
        gradient[i] = (fp - fm) / (2 * h);
      }
    }
    return true;
  }
  int NumParameters() const override { return static_cast<int>(knots_.size()) - 1; }

 private:
  const std::vector<Eigen::Matrix<double, 1, kDims>>& knots_;
  Eigen::Matrix<double, 1, kDims> weights_;
  VehicleConfig config_;
  double theta_mean0_;
};

// Straight-line deceleration at a_max along the velocity at the start, yaw held.
class BrakingTrajectory : public Trajectory {
 public:
  BrakingTrajectory(const VehicleState& from, double a_max)
      : p0_(from.position), yaw_(from.yaw_rad) {
    const double v = from.velocity.norm();
    if (v > 1e-12) {
      u_ = from.velocity / v;
      v0_ = v;
      a_ = a_max;
      duration_ = v / a_max;
    }
  }
  double duration_s() const override { return duration_; }
  VehicleState sample(double t_s) const override {
    const double t = std::clamp(t_s, 0.0, duration_);
    VehicleState st;
    st.time_s = t;
    st.position = p0_ + (v0_ * t - 0.5 * a_ * t * t) * u_;
    st.velocity = (t < duration_ ? v0_ - a_ * t : 0.0) * u_;
    st.acceleration = (t < duration_ ? -a_ : 0.0) * u_;
    st.yaw_rad = wrapAngle(yaw_);
    return st;
  }

 private:
  Eigen::Vector3d p0_, u_ = Eigen::Vector3d::Zero();
  double yaw_, v0_ = 0, a_ = 0, duration_ = 0;
};

}  // namespace

std::unique_ptr<Trajectory> makeBrakingTrajectory(const VehicleConfig& config,
                                                  const VehicleState& from) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("trajectory: vehicle." + why);
  if (!from.position.allFinite() || !from.velocity.allFinite() || !std::isfinite(from.yaw_rad))
    throw InputError("braking trajectory: non-finite start state");
  return std::make_unique<BrakingTrajectory>(from, config.a_max_m_s2);
}

std::unique_ptr<Trajectory> makeTrapezoidalTrajectory(const VehicleConfig& config,
                                                      const std::vector<Waypoint>& path) {
  validateInputs(config, path);
  const CleanPath c = cleanPath(path);
  std::vector<TrapSegment> segments;
  for (size_t i = 0; i + 1 < c.positions.size(); ++i)
    segments.push_back(
        makeTrapSegment(config, c.positions[i], c.positions[i + 1], c.yaws[i], c.yaws[i + 1]));
  return std::make_unique<TrapezoidalTrajectory>(std::move(segments), path[0]);
}

std::unique_ptr<Trajectory> makeMinSnapTrajectory(const VehicleConfig& config,
                                                  const std::vector<Waypoint>& path) {
  validateInputs(config, path);
  const CleanPath c = cleanPath(path);
  const int n = static_cast<int>(c.positions.size()) - 1;
  if (n == 0) return makeTrapezoidalTrajectory(config, path);  // At rest: nothing to optimise.
  std::vector<Eigen::Matrix<double, 1, kDims>> knots(n + 1);
  for (int i = 0; i <= n; ++i) knots[i] << c.positions[i].transpose(), c.yaws[i];
  // Yaw enters the snap cost in metres-equivalent: 1 rad ~ the distance flown while turning it.
  const double w_yaw = config.v_max_m_s / config.yaw_rate_max_rad_s;
  const Eigen::Matrix<double, 1, kDims> weights(1, 1, 1, w_yaw * w_yaw);

  // Initial allocation: the trapezoidal segment times (> 0 since duplicates were dropped).
  std::vector<double> theta(n);
  double theta_mean = 0;
  for (int i = 0; i < n; ++i) {
    const TrapSegment s =
        makeTrapSegment(config, c.positions[i], c.positions[i + 1], c.yaws[i], c.yaws[i + 1]);
    theta[i] = std::log(std::max(s.duration, 1e-3));
    theta_mean += theta[i] / n;
  }
  if (n > 1) {  // With one segment the rest-to-rest degree-9 polynomial has no free shape.
    ceres::GradientProblem problem(new TimeAllocationCost(knots, weights, config, theta_mean));
    ceres::GradientProblemSolver::Options options;
    options.line_search_direction_type = ceres::LBFGS;
    options.max_num_iterations = 30;
    options.function_tolerance = 1e-4;  // 0.01 % of the flight time is plenty.
    options.logging_type = ceres::SILENT;
    ceres::GradientProblemSolver::Summary summary;
    std::vector<double> x = theta;
    ceres::Solve(options, problem, x.data(), &summary);
    if (summary.IsSolutionUsable() &&
        std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }))
      theta = x;
  }
  std::vector<double> T(n);
  for (int i = 0; i < n; ++i) T[i] = std::exp(std::clamp(theta[i], -20.0, 20.0));
  std::vector<SegmentCoeffs> coeffs;
  double J = 0;
  if (!solveMinSnap(knots, T, weights, &coeffs, &J)) return nullptr;
  // Uniform time scaling leaves the tau-coefficients unchanged and divides velocity by k,
  // acceleration by k^2: scale so the binding limit is met at kLimitMargin.
  const double k = peakLimitRatio(coeffs, T, config, 400) / kLimitMargin;
  if (!(k > 0) || !std::isfinite(k)) return nullptr;
  for (double& Ti : T) Ti *= k;
  auto trajectory = std::make_unique<MinSnapTrajectory>(std::move(coeffs), std::move(T));
  Waypoint end;
  end.position = c.positions.back();
  end.yaw_rad = c.yaws.back();
  const double dt = std::min(1e-3, trajectory->duration_s() / (100.0 * n));
  if (!checkTrajectory(*trajectory, config, end, dt, 1e-9, nullptr)) return nullptr;
  return trajectory;
}

std::unique_ptr<Trajectory> makeTrajectory(const VehicleConfig& config,
                                           const std::vector<Waypoint>& path, int* fallbacks) {
  validateInputs(config, path);
  if (config.trajectory == "min_snap") {
    if (auto t = makeMinSnapTrajectory(config, path)) return t;
    if (fallbacks != nullptr) ++*fallbacks;
  }
  return makeTrapezoidalTrajectory(config, path);
}

bool checkTrajectory(const Trajectory& trajectory, const VehicleConfig& config,
                     const Waypoint& path_end, double dt_s, double tolerance, std::string* why) {
  const double T = trajectory.duration_s();
  const double v_lim = config.v_max_m_s * (1 + tolerance);
  const double a_lim = config.a_max_m_s2 * (1 + tolerance);
  const double w_lim = config.yaw_rate_max_rad_s * (1 + tolerance);
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!std::isfinite(T) || T < 0) return fail("duration not finite");
  const long steps = static_cast<long>(std::ceil(T / dt_s));
  for (long i = 0; i <= steps; ++i) {
    const double t = std::min(T, i * dt_s);
    const VehicleState s = trajectory.sample(t);
    const std::string at = " at t = " + std::to_string(t);
    if (!s.position.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite() ||
        !std::isfinite(s.yaw_rad) || !std::isfinite(s.yaw_rate_rad_s))
      return fail("non-finite state" + at);
    if (s.velocity.norm() > v_lim) return fail("speed " + std::to_string(s.velocity.norm()) + at);
    if (s.acceleration.norm() > a_lim)
      return fail("acceleration " + std::to_string(s.acceleration.norm()) + at);
    if (std::abs(s.yaw_rate_rad_s) > w_lim)
      return fail("yaw rate " + std::to_string(s.yaw_rate_rad_s) + at);
  }
  const VehicleState e = trajectory.sample(T);
  if ((e.position - path_end.position).norm() > 1e-6)
    return fail("does not end at the end position");
  if (std::abs(wrapAngle(e.yaw_rad - path_end.yaw_rad)) > 1e-6)
    return fail("does not end at the end yaw");
  if (e.velocity.norm() > 1e-6 || std::abs(e.yaw_rate_rad_s) > 1e-6)
    return fail("does not end at rest");
  return true;
}

std::vector<VehicleState> sampleAtControllerRate(const Trajectory& trajectory,
                                                 const VehicleConfig& config) {
  const double dt = 1.0 / config.controller_rate_hz;
  const double T = trajectory.duration_s();
  std::vector<VehicleState> states;
  const long steps = static_cast<long>(std::floor(T / dt + 1e-9));
  for (long i = 0; i <= steps; ++i) states.push_back(trajectory.sample(i * dt));
  if (states.back().time_s < T) states.push_back(trajectory.sample(T));
  return states;
}

}  // namespace ooe::sim
