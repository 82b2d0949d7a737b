#pragma once
#include <string>

namespace steadymap {
/// "steadymap <major.minor.patch>" — recorded as writer_version in every archive.
std::string writer_version_string();
}  // namespace steadymap
