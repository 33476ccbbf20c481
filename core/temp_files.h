// The temporary files of atomic writes (image_io.h's write_file_atomic) that exist right now, so that a
// SIGINT or SIGTERM handler can remove them before the process ends: an interrupted run leaves no *.tmp-PID
// debris. Up to 64 temporaries are tracked at once (writes on several threads); more are still written,
// just not removed on a signal.
#pragma once

#include <string>

namespace rt {

// Records `path`; returns a slot for forget_temp_file, or -1 when every slot is taken.
int remember_temp_file(const std::string& path);
void forget_temp_file(int slot);

// Unlinks every remembered temporary. Async-signal-safe: only unlink(2) on preformatted paths.
void remove_temp_files_now();

// Installs SIGINT and SIGTERM handlers that call remove_temp_files_now() and then end the process by the
// same signal (so the shell sees the usual 130 / 143); ignores SIGXFSZ, so a file-size limit (ulimit -f)
// makes write(2) fail with EFBIG, reported like a full disk.
void remove_temp_files_on_signal();

} // namespace rt
