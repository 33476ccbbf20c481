#include "app/output_lock.h"

#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace rt {

OutputLock::OutputLock(const std::string& dir) {
    const std::string path = (std::filesystem::path(dir) / ".rastertruth.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw InputError(dir, "", std::string("cannot lock the output folder: ") + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    int err = errno;
    ::close(fd_);
    if (err == EWOULDBLOCK) throw InputError(dir, "", "another rastertruth run is writing into this output folder");
    throw InputError(dir, "", std::string("cannot lock the output folder: ") + std::strerror(err));
}

OutputLock::~OutputLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

} // namespace rt
