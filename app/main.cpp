// rastertruth: a thin main (STYLE.md habit 3). Everything happens in run_cli.
#include "app/cli.h"
#include "core/memory_reuse.h"

int main(int argc, char** argv) {
    rt::keep_freed_memory_for_reuse();
    return rt::run_cli(argc, argv);
}
