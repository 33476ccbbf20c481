// `compare`'s image-pair path: the bytes split in two files (the first byte sets where), both read as
// images (OpenImageIO picks the format by content), then every metric and map computed.
#include "fuzz/fuzz_input.h"

#include "app/compare_inputs.h"
#include "compare/metrics.h"
#include "compare/pair_metrics.h"
#include "compare/size_mismatch.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    rt::fuzz::limit_memory();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) return 0;
    std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    std::size_t split = bytes.size() * data[0] / 255;
    try {
        rt::fuzz::TempInput a(bytes.substr(0, split), "-a.png"), b(bytes.substr(split), "-b.exr");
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
