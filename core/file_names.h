// File names derived from names in a scene (lights, objects), which are user input: never used raw.
#pragma once

#include <cstddef>
#include <string>

namespace rt {

// "<index>_<name>" with every character outside [A-Za-z0-9_-] replaced by '_' and the name cut to 48
// characters: no '/', no "..", no empty or hidden name, and distinct names for distinct indices even when
// two names are the same. E.g. (1, "sphere") -> "1_sphere", (2, "x/../..") -> "2_x______".
std::string file_name_part(std::size_t index, const std::string& name);

} // namespace rt
