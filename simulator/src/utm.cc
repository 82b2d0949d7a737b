#include "steadymap/simulator/utm.h"

#include <cmath>

namespace steadymap::sim {
namespace {

constexpr double kA = 6378137.0, kF = 1.0 / 298.257223563, kK0 = 0.9996, kE0 = 500000.0;
constexpr double kN = kF / (2.0 - kF);
constexpr double kRect = kA / (1.0 + kN) * (1.0 + kN * kN / 4.0 + kN * kN * kN * kN / 64.0);
constexpr double kDeg = M_PI / 180.0;

double central_meridian(int zone) { return (zone * 6.0 - 183.0) * kDeg; }

}  // namespace

LatLon utm_to_latlon(const Utm& utm, int zone) {
  const double n = kN, n2 = n * n, n3 = n2 * n;
  const double beta[3] = {n / 2 - 2 * n2 / 3 + 37 * n3 / 96, n2 / 48 + n3 / 15, 17 * n3 / 480};
  const double delta[3] = {2 * n - 2 * n2 / 3 - 2 * n3, 7 * n2 / 3 - 8 * n3 / 5, 56 * n3 / 15};
  const double xi = utm.northing / (kK0 * kRect), eta = (utm.easting - kE0) / (kK0 * kRect);
  double xi_p = xi, eta_p = eta;
  for (int j = 1; j <= 3; ++j) {
    xi_p -= beta[j - 1] * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
    eta_p -= beta[j - 1] * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
  }
  const double chi = std::asin(std::sin(xi_p) / std::cosh(eta_p));
  double phi = chi;
  for (int j = 1; j <= 3; ++j) phi += delta[j - 1] * std::sin(2 * j * chi);
  const double lambda = central_meridian(zone) + std::atan2(std::sinh(eta_p), std::cos(xi_p));
  return {phi / kDeg, lambda / kDeg};
}

Utm latlon_to_utm(const LatLon& ll, int zone) {
  const double n = kN, n2 = n * n, n3 = n2 * n;
  const double alpha[3] = {n / 2 - 2 * n2 / 3 + 5 * n3 / 16, 13 * n2 / 48 - 3 * n3 / 5, 61 * n3 / 240};
  const double phi = ll.lat_deg * kDeg, dl = ll.lon_deg * kDeg - central_meridian(zone);
  const double c = 2 * std::sqrt(n) / (1 + n);
  const double t = std::sinh(std::atanh(std::sin(phi)) - c * std::atanh(c * std::sin(phi)));
  const double xi_p = std::atan2(t, std::cos(dl)), eta_p = std::atanh(std::sin(dl) / std::sqrt(1 + t * t));
  double xi = xi_p, eta = eta_p;
  for (int j = 1; j <= 3; ++j) {
    xi += alpha[j - 1] * std::sin(2 * j * xi_p) * std::cosh(2 * j * eta_p);
    eta += alpha[j - 1] * std::cos(2 * j * xi_p) * std::sinh(2 * j * eta_p);
  }
  return {kK0 * kRect * xi, kE0 + kK0 * kRect * eta};
}

}  // namespace steadymap::sim
