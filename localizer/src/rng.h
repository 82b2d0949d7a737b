#pragma once
// The particle filter's random streams: the project's StreamRng (formats/core/rng.h) keyed by
// (seed, purpose, particle index, step counter), so particle i draws the same numbers at step k
// whatever thread runs it.
#include <cstdint>

#include "steadymap/formats/core/rng.h"

namespace steadymap::internal {

/// What a stream is used for: keeps the streams of different uses of one particle apart.
enum class RngPurpose : std::uint64_t { kInit = 1, kMotion = 2, kResample = 3, kRecovery = 4, kRoughen = 5 };

using steadymap::StreamRng;

}  // namespace steadymap::internal
