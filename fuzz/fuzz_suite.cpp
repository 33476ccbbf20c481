// Suite loader of `rastertruth check`.
#include "fuzz/fuzz_input.h"

#include "app/suite_load.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    rt::fuzz::limit_memory();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        rt::fuzz::TempInput file(std::string(reinterpret_cast<const char*>(data), size), ".json");
        rt::load_suite(file.path);
    } catch (const rt::InputError&) {
    }
    return 0;
}
