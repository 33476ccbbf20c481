#include "core/memory_reuse.h"

#include <malloc.h>

namespace rt {

void keep_freed_memory_for_reuse() {
    // Blocks up to 256 MiB come from the heap rather than their own mapping, and up to 2 GiB of freed heap is kept
    // rather than trimmed: the largest render targets of a default scene fit many times over.
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 2047 * 1024 * 1024);
}

} // namespace rt
