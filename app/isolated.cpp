#include "app/isolated.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace rt {

namespace {

// Writes all of `data` to `fd`; false when the pipe breaks (the parent went away).
bool write_all(int fd, const std::string& data) {
    std::size_t done = 0;
    while (done < data.size()) {
        ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += std::size_t(n);
    }
    return true;
}

std::string read_all(int fd) {
    std::string out;
    char buf[65536];
    for (;;) {
        ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return out;
        out.append(buf, std::size_t(n));
    }
}

[[noreturn]] void child(int fd, const std::function<std::string()>& work) {
    bool ok = false;
    try {
        ok = write_all(fd, work());
    } catch (...) {  // work reports its own errors in its result; anything escaping is a death like a crash
    }
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(ok ? 0 : 70);
}

int wait_for(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    return status;
}

std::string signal_text(int sig) {
    const char* abbrev = sigabbrev_np(sig);
    return "killed by signal " + std::to_string(sig) + (abbrev ? std::string(" (SIG") + abbrev + ")" : std::string());
}

} // namespace

IsolatedResult run_isolated(const std::function<std::string()>& work) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::fflush(stdout);
    std::fflush(stderr);
    pid_t pid = ::fork();
    if (pid < 0) {
        int err = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error(std::string("fork: ") + std::strerror(err));
    }
    if (pid == 0) {
        ::close(fds[0]);
        child(fds[1], work);
    }
    ::close(fds[1]);
    IsolatedResult r;
    r.output = read_all(fds[0]);
    ::close(fds[0]);
    int status = wait_for(pid);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) r.finished = true;
    else if (WIFSIGNALED(status)) r.signal = WTERMSIG(status), r.failure = signal_text(WTERMSIG(status));
    else r.failure = "exited with status " + std::to_string(WEXITSTATUS(status)) + " before giving a result";
    if (!r.finished) r.output.clear();
    return r;
}

} // namespace rt
