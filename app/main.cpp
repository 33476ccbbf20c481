// rastertruth: a thin main (STYLE.md habit 3). Everything happens in run_cli.
#include "app/cli.h"

int main(int argc, char** argv) {
    return rt::run_cli(argc, argv);
}
