// Where timings were measured, recorded beside them: times mean little without the machine.
#pragma once

#include <nlohmann/json.hpp>

namespace rt {

// {"os": uname sysname and release, "arch": uname machine, "cpu": /proc/cpuinfo "model name" (or ""),
//  "logical_cpus": std::thread::hardware_concurrency(), "load_average": /proc/loadavg's 1, 5 and 15 minutes
//  (empty where it cannot be read)}. Recorded beside sweeps' and the bench's timings.
nlohmann::json machine_json();

} // namespace rt
