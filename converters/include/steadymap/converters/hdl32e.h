#pragma once
// The Velodyne HDL-32E of the Oxford Radar RobotCar vehicle (CONVENTIONS §1.2–1.3): the one
// description of the sensor and of the SDK's raw layout, used by the converters (readers, the SDK
// conversion) and by the simulator (ray casting, the files it writes).
// Sensor frame: the SDK's, z DOWN; the lasers fire from (0, 0, −kHdl32BaseToFire).
#include <array>

namespace steadymap {

constexpr int kHdl32Lasers = 32;  ///< lasers per firing (one column of the raw .png)
/// "Elevation" of laser k (rad) in the z-down sensor frame, so positive = below the horizon:
/// k = 0 (−0.1862) looks most upward. The ring index of a point is its laser index.
constexpr std::array<double, kHdl32Lasers> kHdl32Elevations = {
    -0.1862, -0.1628, -0.1396, -0.1164, -0.0930, -0.0698, -0.0466, -0.0232, 0.0,    0.0232, 0.0466,
    0.0698,  0.0930,  0.1164,  0.1396,  0.1628,  0.1862,  0.2094,  0.2327,  0.2560, 0.2793, 0.3025,
    0.3259,  0.3491,  0.3723,  0.3957,  0.4189,  0.4421,  0.4655,  0.4887,  0.5119, 0.5353};
constexpr double kHdl32BaseToFire = 0.090805;    ///< m, firing height above the sensor origin
constexpr double kVelodyneMinRange = 1.0;        ///< m, the SDK drops raw returns at or below
constexpr double kHdl32RangeResolution = 0.002;  ///< m per raw range unit
constexpr int kHdl32AzimuthUnits = 36000;        ///< raw azimuth units per turn
constexpr double kHdl32AzimuthResolution = 2.0 * 3.14159265358979323846 / 36000.0;  ///< rad per raw unit
constexpr int kHdl32PngRows = 106;  ///< rows of the raw .png layout (see velodyne.h)

}  // namespace steadymap
