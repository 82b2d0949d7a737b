#include "steadymap/simulator/nav.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/utm.h"

namespace steadymap::sim {

const char* const kInsHeader =
    "timestamp,ins_status,latitude,longitude,altitude,northing,easting,down,utm_zone,velocity_north,velocity_east,"
    "velocity_down,roll,pitch,yaw";
const char* const kGpsHeader =
    "timestamp,num_satellites,latitude,longitude,altitude,latitude_sigma,longitude_sigma,altitude_sigma,northing,"
    "easting,down,utm_zone";
const char* const kRadarOdometryHeader =
    "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,destination_radar_timestamp";

Eigen::Isometry3d InsPose::T_utm_ins() const { return se3_from_xyzrpy(northing, easting, down, roll, pitch, yaw); }

namespace {

constexpr int kZone = 30;

// First-order Gauss–Markov process with stationary σ and correlation time τ.
struct GaussMarkov {
  double sigma, tau, x = 0.0;
  double step(double dt, Rng& rng) {
    const double a = std::exp(-dt / tau);
    x = a * x + sigma * std::sqrt(1.0 - a * a) * rng.normal();
    return x;
  }
};

struct Span {
  double t0, t1;
  Eigen::Vector3d error;
  const char* status;
};

std::vector<Span> bad_spans(const Traversal& trav, const NavConfig& c, Rng& rng) {
  std::vector<Span> spans;
  if (trav.duration() < 15.0) return spans;
  static const char* const kStatus[] = {"INS_HIGH_VARIANCE", "INS_SOLUTION_FREE"};
  for (int i = 0; i < c.ins_bad_spans; ++i) {
    const double t0 = rng.uniform(5.0, trav.duration() - 5.0);
    const double dir = rng.uniform(0.0, 2.0 * M_PI);
    spans.push_back({t0, t0 + rng.uniform(c.ins_bad_min, c.ins_bad_max),
                     c.ins_bad_error * Eigen::Vector3d(std::cos(dir), std::sin(dir), 0.3 * rng.normal()), kStatus[i % 2]});
  }
  return spans;
}

Eigen::Isometry3d T_utm_ins_true(const Traversal& trav, double t) {
  static const Eigen::Isometry3d T_stereo_ins = T_stereo("ins");
  return trav.town().T_utm_local * trav.T_local_stereo(t) * T_stereo_ins;
}

void rpy_of(const Eigen::Matrix3d& R, double* roll, double* pitch, double* yaw) {
  *yaw = std::atan2(R(1, 0), R(0, 0));
  *pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  *roll = std::atan2(R(2, 1), R(2, 2));
}

// The INS error model: slow Gauss–Markov drift of position and yaw, white noise on everything.
struct InsNoise {
  GaussMarkov north, east, down, yaw;
  explicit InsNoise(const NavConfig& c)
      : north{c.ins_drift_xy, c.ins_drift_tau}, east{c.ins_drift_xy, c.ins_drift_tau}, down{c.ins_drift_z, c.ins_drift_tau},
        yaw{c.ins_yaw_drift, c.ins_drift_tau} {}
};

// One ins.csv row at time ts (s since the start) with its noise; returns the status written.
const char* ins_row(const Traversal& trav, const NavConfig& c, const std::vector<Span>& spans, double ts,
                    Timestamp stamp, double dt, InsNoise& noise, Rng& rng, char* line, std::size_t size) {
  const Eigen::Isometry3d T = T_utm_ins_true(trav, ts);
  // Random draws one per statement: the order of function arguments is unspecified in C++.
  Eigen::Vector3d p = T.translation();
  p.x() += noise.north.step(dt, rng);
  p.y() += noise.east.step(dt, rng);
  p.z() += noise.down.step(dt, rng);
  p.x() += c.ins_white_xy * rng.normal();
  p.y() += c.ins_white_xy * rng.normal();
  p.z() += c.ins_white_z * rng.normal();
  const char* status = "INS_SOLUTION_GOOD";
  for (const Span& sp : spans) {
    if (ts >= sp.t0 && ts < sp.t1) {
      status = sp.status;
      p += sp.error;
    }
  }
  Eigen::Vector3d v = (T_utm_ins_true(trav, ts + 0.01).translation() - T_utm_ins_true(trav, ts - 0.01).translation()) / 0.02;
  double roll, pitch, yaw;
  rpy_of(T.linear(), &roll, &pitch, &yaw);
  roll += c.ins_attitude_white * rng.normal();
  pitch += c.ins_attitude_white * rng.normal();
  yaw += noise.yaw.step(dt, rng);
  yaw = std::remainder(yaw + c.ins_attitude_white * rng.normal(), 2.0 * M_PI);
  for (int i = 0; i < 3; ++i) v[i] += c.ins_velocity_white * rng.normal();
  const LatLon ll = utm_to_latlon({p.x(), p.y()}, kZone);
  std::snprintf(line, size, "%019" PRId64 ",%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,30U,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                static_cast<std::int64_t>(stamp), status, ll.lat_deg, ll.lon_deg, -p.z(), p.x(), p.y(), p.z(), v.x(), v.y(),
                v.z(), roll, pitch, yaw);
  return status;
}

void make_ins(const Traversal& trav, const NavConfig& c, Rng& rng, NavFiles* out) {
  InsNoise noise(c);
  const std::vector<Span> spans = bad_spans(trav, c, rng);
  std::string& s = out->ins_csv;
  s = std::string(kInsHeader) + "\n";
  const double dt = c.ins_period_us * 1e-6;
  char line[512];
  Timestamp last = 0;
  for (double t = -1.0; t <= trav.duration() + 0.2; t += dt) {
    const Timestamp stamp = std::max<Timestamp>(last + 1, trav.spec().start_us + std::llround(t * 1e6 + rng.normal(0.0, c.ins_jitter_us)));
    last = stamp;
    const double ts = static_cast<double>(stamp - trav.spec().start_us) * 1e-6;
    const char* status = ins_row(trav, c, spans, ts, stamp, dt, noise, rng, line, sizeof line);
    if (out->ins_rows == 0) {  // the world frame is defined by these values as written
      InsPose& f = out->first_ins;
      f.stamp_us = stamp;
      std::sscanf(line, "%*[^,],%*[^,],%*[^,],%*[^,],%*[^,],%lf,%lf,%lf,%*[^,],%*[^,],%*[^,],%*[^,],%lf,%lf,%lf",
                  &f.northing, &f.easting, &f.down, &f.roll, &f.pitch, &f.yaw);
    }
    out->ins_not_good += std::strcmp(status, "INS_SOLUTION_GOOD") != 0;
    ++out->ins_rows;
    s += line;
  }
}

void make_gps(const Traversal& trav, const NavConfig& c, Rng& rng, NavFiles* out) {
  GaussMarkov en{c.gps_drift, c.gps_tau}, ee{c.gps_drift, c.gps_tau}, ed{1.5 * c.gps_drift, c.gps_tau};
  std::string& s = out->gps_csv;
  s = std::string(kGpsHeader) + "\n";
  const double dt = c.gps_period_us * 1e-6;
  int sats = 8;
  char line[512];
  for (double t = -1.0 + rng.uniform(0.0, dt); t <= trav.duration() + 0.2; t += dt) {
    const Timestamp stamp = trav.spec().start_us + std::llround(t * 1e6 + rng.normal(0.0, 150.0));
    const double ts = static_cast<double>(stamp - trav.spec().start_us) * 1e-6;
    Eigen::Vector3d p = T_utm_ins_true(trav, ts).translation();
    p.x() += en.step(dt, rng);
    p.y() += ee.step(dt, rng);
    p.z() += ed.step(dt, rng);
    p.x() += c.gps_white * rng.normal();
    p.y() += c.gps_white * rng.normal();
    p.z() += 1.5 * c.gps_white * rng.normal();
    if (rng.bernoulli(0.02)) sats = std::clamp(sats + (rng.bernoulli(0.5) ? 1 : -1), 5, 12);
    const double sigma = 0.5 + 4.0 / sats + 0.1 * std::abs(rng.normal());
    const LatLon ll = utm_to_latlon({p.x(), p.y()}, kZone);
    std::snprintf(line, sizeof line, "%019" PRId64 ",%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,30U\n",
                  static_cast<std::int64_t>(stamp), sats, ll.lat_deg, ll.lon_deg, -p.z(), sigma, 0.9 * sigma,
                  1.3 * sigma, p.x(), p.y(), p.z());
    s += line;
    ++out->gps_rows;
  }
}

// A smooth Gauss–Markov process over distance: a first-order one (correlation length ℓ) passed
// through a first-order low-pass of the same ℓ. Its stationary σ is `sigma`, and unlike the first
// order alone its change over a row is ~ σ·Δs/ℓ, not σ·√(2Δs/ℓ): a slow error with no roughness.
struct SmoothGaussMarkov {
  GaussMarkov inner;
  double x = 0.0;
  SmoothGaussMarkov(double sigma, double length, Rng& rng) : inner{sigma * std::sqrt(2.0), length} {
    inner.x = inner.sigma * rng.normal();  // stationary start: var(x) = σ_inner²/2, cov(x, inner) = σ_inner²/2
    x = 0.5 * inner.x + 0.5 * inner.sigma * rng.normal();
  }
  void step(double ds, Rng& rng) {
    inner.step(ds, rng);
    const double a = std::exp(-ds / inner.tau);
    x = a * x + (1.0 - a) * inner.x;
  }
};

// The ground truth's error along the drive (CONVENTIONS §1.5.1), over the distance driven, from
// the stationary distribution: a smooth slow position (local frame) and heading error, and a
// jitter in the radar frame (first order, correlation length well below a row's travel). At rest
// neither changes.
struct GroundTruthError {
  SmoothGaussMarkov x, y, yaw;
  GaussMarkov jitter_x, jitter_y, jitter_yaw;
  GroundTruthError(const NavConfig& c, Rng& rng)
      : x(c.gt_slow_xy, c.gt_slow_length, rng), y(c.gt_slow_xy, c.gt_slow_length, rng),
        yaw(c.gt_slow_xy * std::sqrt(2.0) / c.gt_slow_length, c.gt_slow_length, rng), jitter_x{c.gt_jitter_x, c.gt_jitter_length},
        jitter_y{c.gt_jitter_y, c.gt_jitter_length}, jitter_yaw{c.gt_jitter_yaw, c.gt_jitter_length} {
    for (GaussMarkov* g : {&jitter_x, &jitter_y, &jitter_yaw}) g->x = g->sigma * rng.normal();
  }
  /// The perturbed pose of T_local_radar after driving `ds` metres since the previous one.
  Eigen::Isometry3d perturb(const Eigen::Isometry3d& T_local_radar, double ds, Rng& rng) {
    for (SmoothGaussMarkov* g : {&x, &y, &yaw}) g->step(ds, rng);
    for (GaussMarkov* g : {&jitter_x, &jitter_y, &jitter_yaw}) g->step(ds, rng);
    Eigen::Isometry3d T = T_local_radar;
    T.linear() = Eigen::AngleAxisd(yaw.x, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
    T.translation() += Eigen::Vector3d(x.x, y.x, 0.0);
    return T * to_isometry({jitter_x.x, jitter_y.x, jitter_yaw.x});
  }
};

void make_radar(const Traversal& trav, const NavConfig& c, Rng& rng, Rng& error_rng, NavFiles* out) {
  static const Eigen::Isometry3d T_stereo_radar = T_stereo("radar");
  std::string& ts_file = out->radar_timestamps;
  std::string& odo = out->radar_odometry_csv;
  odo = std::string(kRadarOdometryHeader) + "\n";
  const Timestamp start = trav.spec().start_us;
  Timestamp sweep = start - 500000 + std::llround(rng.uniform(0.0, 250000.0));
  Timestamp prev_sweep = 0, prev_pose = 0;
  GroundTruthError error(c, error_rng);
  Eigen::Isometry3d prev_true = Eigen::Isometry3d::Identity(), prev;
  char line[512];
  while (static_cast<double>(sweep - start) * 1e-6 + 0.15 <= trav.duration() + 0.2) {
    const Timestamp pose = sweep + std::llround(c.radar_mid_sweep_us + rng.normal(0.0, 400.0));
    const Eigen::Isometry3d T_true = trav.T_local_stereo_at(pose) * T_stereo_radar;
    const double ds = prev_sweep != 0 ? (T_true.translation() - prev_true.translation()).norm() : 0.0;
    const Eigen::Isometry3d T = error.perturb(T_true, ds, error_rng);
    std::snprintf(line, sizeof line, "%" PRId64 " 1\n", static_cast<std::int64_t>(sweep));
    ts_file += line;
    if (prev_sweep != 0) {
      const Pose2 rel = to_pose2(prev.inverse() * T);
      std::snprintf(line, sizeof line, "%" PRId64 ",%" PRId64 ",%.6f,%.6f,0.000000,0.000000,0.000000,%.6f,%" PRId64 ",%" PRId64 "\n",
                    static_cast<std::int64_t>(pose), static_cast<std::int64_t>(prev_pose),
                    rel.x, rel.y, rel.yaw, static_cast<std::int64_t>(sweep),
                    static_cast<std::int64_t>(prev_sweep));
      odo += line;
      ++out->radar_rows;
    }
    prev = T;
    prev_true = T_true;
    prev_sweep = sweep;
    prev_pose = pose;
    sweep += std::llround(c.radar_period_us + rng.normal(0.0, c.radar_jitter_us));
  }
}

}  // namespace

NavFiles make_nav_files(const Traversal& traversal, const NavConfig& config, std::uint64_t stream) {
  NavFiles out;
  Rng ins_rng(stream_seed(stream, 1)), gps_rng(stream_seed(stream, 2)), radar_rng(stream_seed(stream, 3)),
      gt_error_rng(stream_seed(stream, 4));
  make_ins(traversal, config, ins_rng, &out);
  make_gps(traversal, config, gps_rng, &out);
  make_radar(traversal, config, radar_rng, gt_error_rng, &out);
  return out;
}

}  // namespace steadymap::sim
