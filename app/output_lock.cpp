#include "app/output_lock.h"

#include "core/error.h"
#include "core/temp_files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rt {

namespace {

[[noreturn]] void cannot_lock(const std::string& dir, int err) {
    if (err == EWOULDBLOCK) throw InputError(dir, "", "another rastertruth run is writing into this output folder");
    throw InputError(dir, "", std::string("cannot lock the output folder: ") + std::strerror(err));
}

// True when `fd` is still the file at `path`: a run that ended may have removed it after this one opened it.
bool still_linked(int fd, const std::string& path) {
    struct stat held {}, named {};
    return ::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
           held.st_ino == named.st_ino;
}

} // namespace

OutputLock::OutputLock(const std::string& dir) : path_((std::filesystem::path(dir) / ".rastertruth.lock").string()) {
    for (;;) {
        fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd_ < 0) cannot_lock(dir, errno);
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            int err = errno;
            ::close(fd_);
            cannot_lock(dir, err);
        }
        if (still_linked(fd_, path_)) break;
        ::close(fd_);  // locked a file the previous holder had just removed: take the new one
    }
    slot_ = remember_temp_file(path_);  // removed by a SIGINT or SIGTERM as well
}

OutputLock::~OutputLock() {
    forget_temp_file(slot_);
    ::unlink(path_.c_str());  // before closing, so no other run can lock the file and then see it vanish
    ::close(fd_);             // closing releases the lock
}

} // namespace rt
