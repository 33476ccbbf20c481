// glTF loader: .glb when the bytes start with the binary magic "glTF", else .gltf (JSON).
#include "fuzz/fuzz_input.h"

#include "core/gltf_load.h"

#include <cstring>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    rt::fuzz::limit_memory();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    try {
        rt::fuzz::TempInput file(bytes, binary ? ".glb" : ".gltf");
        rt::load_gltf(file.path);
    } catch (const rt::InputError&) {
    }
    return 0;
}
