#include "core/machine.h"

#include <fstream>
#include <string>
#include <thread>

#include <sys/utsname.h>

namespace rt {

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("model name", 0) != 0) continue;
        std::size_t colon = line.find(':');
        return colon == std::string::npos ? "" : line.substr(line.find_first_not_of(' ', colon + 1));
    }
    return "";
}

nlohmann::json load_average() {
    std::ifstream in("/proc/loadavg");
    nlohmann::json loads = nlohmann::json::array();
    double l = 0.0;
    for (int i = 0; i < 3 && (in >> l); ++i) loads.push_back(l);
    return loads;
}

} // namespace

nlohmann::json machine_json() {
    utsname u{};
    bool ok = uname(&u) == 0;
    return {{"os", ok ? std::string(u.sysname) + " " + u.release : ""},
            {"arch", ok ? std::string(u.machine) : ""},
            {"cpu", cpu_model()},
            {"logical_cpus", std::thread::hardware_concurrency()},
            {"load_average", load_average()}};
}

} // namespace rt
