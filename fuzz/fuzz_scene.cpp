// Scene JSON loader with --set overrides: the first line, when it holds '=', is one "key=value" override;
// the rest is the scene file.
#include "fuzz/fuzz_input.h"

#include "core/scene_load.h"
#include "core/scene_schema.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    rt::fuzz::limit_memory();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    std::vector<rt::Override> overrides;
    std::size_t eol = bytes.find('\n');
    try {
        if (eol != std::string::npos && bytes.substr(0, eol).find('=') != std::string::npos) {
            overrides.push_back(rt::parse_override(bytes.substr(0, eol)));
            bytes = bytes.substr(eol + 1);
        }
        rt::fuzz::TempInput file(bytes, ".json");
        rt::load_scene(file.path, overrides);
    } catch (const rt::InputError&) {
    }
    return 0;
}
