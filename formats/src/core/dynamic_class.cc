#include "steadymap/formats/core/dynamic_class.h"

#include <cctype>

#include "steadymap/formats/core/error.h"

namespace steadymap {

char to_char(DynamicClass c) {
  switch (c) {
    case DynamicClass::kStatic: return 'S';
    case DynamicClass::kSemiStatic: return 'E';
    case DynamicClass::kDynamic: return 'D';
  }
  return '?';
}

ClassSet ClassSet::parse(const std::string& text) {
  ClassSet set;
  for (char ch : text) {
    switch (std::toupper(static_cast<unsigned char>(ch))) {
      case 'S': set.insert(DynamicClass::kStatic); break;
      case 'E': set.insert(DynamicClass::kSemiStatic); break;
      case 'D': set.insert(DynamicClass::kDynamic); break;
      case ',': case ' ': break;
      default:
        throw InputError("class set '" + text + "': expected letters S, E, D separated by commas, found '" +
                         std::string(1, ch) + "'");
    }
  }
  if (set.empty()) throw InputError("class set '" + text + "': expected at least one of S, E, D");
  return set;
}

std::string ClassSet::to_string() const {
  std::string out;
  for (DynamicClass c : {DynamicClass::kStatic, DynamicClass::kSemiStatic, DynamicClass::kDynamic}) {
    if (!contains(c)) continue;
    if (!out.empty()) out += ',';
    out += to_char(c);
  }
  return out;
}

}  // namespace steadymap
