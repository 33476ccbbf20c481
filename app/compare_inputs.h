// The inputs of `rastertruth compare`: two image files (channels selected), their display-encoded versions
// for SSIM and LDR-FLIP, an optional mask image; and the CSV row it appends.
#pragma once

#include "compare/thresholds.h"
#include "core/image.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

struct ComparePair {
    Image reference;          // stored values of the selected channels (as idiff reads them)
    Image test;
    Image reference_display;  // 8-bit/16-bit files: as stored; float files (EXR, HDR): clamped, sRGB-encoded
    Image test_display;
    std::vector<float> mask;  // width * height mask values (first channel), empty without --mask
};

// `channels`: 3 comma-separated names ("R,G,B", "diffuse.R,diffuse.G,diffuse.B") or 1 (compared as grey).
// Throws InputError for a missing file or channel, SizeMismatch when sizes (or the mask's) differ.
ComparePair load_compare_pair(const std::string& reference, const std::string& test, const std::string& channels,
                              const std::string& mask);

// Appends one row to `path`, writing the header first when the file is new or empty. Columns: reference, test,
// mask, then csv_columns() (empty when not computed), verdict. Throws InputError when it cannot write.
void append_csv_row(const std::string& path, const std::string& reference, const std::string& test,
                    const std::string& mask, const nlohmann::json& all, const Verdict& verdict);

// The metric columns of the CSV file, in order.
const std::vector<std::string>& csv_columns();

} // namespace rt
