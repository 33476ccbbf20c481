#include "core/temp_files.h"

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace rt {

namespace {

constexpr int slots = 64;
constexpr std::size_t max_path = 4096;

struct Slot {
    std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a path
    char path[max_path] = {};
};

Slot table[slots];

void on_signal(int sig) {
    remove_temp_files_now();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

} // namespace

int remember_temp_file(const std::string& path) {
    if (path.size() >= max_path) return -1;
    for (int i = 0; i < slots; ++i) {
        int expected = 0;
        if (!table[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(table[i].path, path.c_str(), path.size() + 1);
        table[i].state.store(2);
        return i;
    }
    return -1;
}

void forget_temp_file(int slot) {
    if (slot >= 0 && slot < slots) table[slot].state.store(0);
}

void remove_temp_files_now() {
    for (Slot& s : table)
        if (s.state.load() == 2) ::unlink(s.path);
}

void remove_temp_files_on_signal() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGXFSZ, SIG_IGN);  // over a file-size limit, write(2) fails with EFBIG and is reported
}

} // namespace rt
