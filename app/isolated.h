// One piece of work in a child process of its own, so that a crash in it (a segfault, an abort, a sanitizer
// report, the kernel's OOM killer) ends only that piece: `check` runs each case this way and reports a case
// that died as its JUnit <error> while the other cases still run. The parent must not have started threads
// (TBB, OpenImageIO, Embree) before the fork: the child would inherit their locks but not the threads.
#pragma once

#include <functional>
#include <string>

namespace rt {

struct IsolatedResult {
    bool finished = false;  // the work returned (or threw, as work's own result); false: the child died
    std::string output;     // what the work returned, when finished
    std::string failure;    // how the child ended otherwise: "killed by signal 11 (SIGSEGV)", "exited with status 3"
    int signal = 0;         // the signal that ended the child, 0 if none
};

// Runs `work` in a fork()ed child and returns the string it returned (sent through a pipe). The child ends with
// _exit after flushing stdout and stderr, so nothing the parent buffered is printed twice.
IsolatedResult run_isolated(const std::function<std::string()>& work);

} // namespace rt
