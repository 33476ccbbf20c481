#include "bench_json.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rt::bench {

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("model name", 0) != 0) continue;
        std::size_t colon = line.find(':');
        if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
    return "unknown";
}

nlohmann::json load_average() {
    std::ifstream in("/proc/loadavg");
    nlohmann::json loads = nlohmann::json::array();
    double l = 0.0;
    for (int i = 0; i < 3 && (in >> l); ++i) loads.push_back(l);
    return loads;
}

} // namespace

nlohmann::json machine_info() {
    return {{"cpus", std::thread::hardware_concurrency()}, {"cpu_model", cpu_model()},
            {"load_average", load_average()}};
}

void write_json(const std::string& path, const nlohmann::json& doc) {
    std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << doc.dump(2) << '\n';
        if (!out) throw std::runtime_error("cannot write " + tmp);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error("cannot write " + path);
    }
}

} // namespace rt::bench
