// Where a sweep ran, recorded beside its timings: times mean little without the machine.
#pragma once

#include <nlohmann/json.hpp>

namespace rt {

// {"os": uname sysname and release, "arch": uname machine, "cpu": /proc/cpuinfo "model name" (or ""),
//  "logical_cpus": std::thread::hardware_concurrency()}
nlohmann::json machine_json();

} // namespace rt
