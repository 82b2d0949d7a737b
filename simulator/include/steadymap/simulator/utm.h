#pragma once
// UTM ↔ latitude/longitude on WGS84 (Krüger series to third order: sub-millimetre in a zone),
// northern hemisphere. Oxford is in zone 30 (central meridian 3° W), band U.
namespace steadymap::sim {

struct LatLon {
  double lat_deg = 0.0, lon_deg = 0.0;
};
struct Utm {
  double northing = 0.0, easting = 0.0;
};

LatLon utm_to_latlon(const Utm& utm, int zone);
Utm latlon_to_utm(const LatLon& ll, int zone);

}  // namespace steadymap::sim
