// `compare`'s image-pair path: the bytes are two files, the first 4 bytes (little-endian) giving the length of
// the first (clamped to what there is), both read as images (OpenImageIO picks the format by content), then
// every metric and map computed. fuzz.sh seeds it with pairs of small PNG and EXR files written this way.
#include "fuzz/fuzz_input.h"

#include "app/compare_inputs.h"
#include "compare/metrics.h"
#include "compare/pair_metrics.h"
#include "compare/size_mismatch.h"

#include <algorithm>

// The name's extension from the content, so that OpenImageIO tries the right reader first: .exr or .png.
std::string extension_of(const std::string& bytes) {
    return bytes.compare(0, 4, "\x76\x2f\x31\x01") == 0 ? ".exr" : ".png";
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    rt::fuzz::limit_memory();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 4) return 0;
    std::string bytes(reinterpret_cast<const char*>(data + 4), size - 4);
    const std::size_t first = data[0] | std::size_t(data[1]) << 8 | std::size_t(data[2]) << 16 | std::size_t(data[3]) << 24;
    const std::size_t split = std::min(first, bytes.size());
    try {
        const std::string first_file = bytes.substr(0, split), second_file = bytes.substr(split);
        rt::fuzz::TempInput a(first_file, "-a" + extension_of(first_file)), b(second_file, "-b" + extension_of(second_file));
        rt::ComparePair p = rt::load_compare_pair(rt::CompareInputs{a.path, b.path, "", "", ""});
        rt::MetricOptions mo;
        mo.which = rt::parse_metric_set("all");
        rt::Metrics m = rt::compute_metrics(p.reference, p.test, mo.threshold, nullptr);
        rt::PairMaps maps = rt::compute_maps(p.reference, p.test, p.reference_display, p.test_display, mo);
        rt::pair_metrics_json(m, maps, mo, nullptr);
    } catch (const rt::InputError&) {
    } catch (const rt::SizeMismatch&) {
    }
    return 0;
}
