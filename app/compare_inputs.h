// The inputs of `rastertruth compare`: two image files (channels selected), their display-encoded versions
// for SSIM and LDR-FLIP, an optional mask image; and the CSV row it appends. Which channels are compared, and
// when a mismatch is an error instead of being made to agree, is in docs/metrics.md ("Channels").
#pragma once

#include "compare/thresholds.h"
#include "core/image.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// How to read the two files. `channels` empty: R,G,B of each file when it has them, else its only non-alpha
// channel (grey); "LIST" names the same channels in both files, "REF_LIST:TEST_LIST" each file's own. A list
// holds 3 comma-separated channel names ("diffuse.R,diffuse.G,diffuse.B") or 1 (compared as grey).
struct CompareInputs {
    std::string reference;
    std::string test;
    std::string channels;
    std::string mask;          // mask image, "" for none
    std::string mask_channel;  // its channel; "" for its only channel (or R of an R,G,B(,A) picture)
};

struct ComparePair {
    Image reference;          // stored values of the selected channels (as idiff reads them); alpha: the file's, or 1
    Image test;
    Image reference_display;  // 8-bit/16-bit files: as stored; float files (EXR, HDR): clamped, sRGB-encoded
    Image test_display;
    std::vector<float> mask;  // width * height mask values, empty without a mask
    std::vector<std::string> reference_channels;  // the channels compared, as named in each file
    std::vector<std::string> test_channels;
    std::vector<std::string> unmatched;  // channels of one file only that are not compared ("Z (test only)")
};

// Throws InputError (key --channels or --mask) for a missing file or channel, a file without R, G, B whose
// channels were not named, a channel-count mismatch (1 vs 3) not resolved by --channels, a mask without an
// unambiguous channel or with no pixel > 0.5; SizeMismatch when sizes (or the mask's) differ.
ComparePair load_compare_pair(const CompareInputs& inputs);

// Largest |alpha_ref - alpha_test| over the pixels with mask > 0.5 (all without a mask) whose alphas are finite;
// a file without alpha is opaque (1). 0 when no pixel counts.
double alpha_max(const ComparePair& pair);

// Appends one row to `path`, writing the header first when the file is new or empty. Columns: reference, test,
// mask, then csv_columns() (empty when not computed), verdict. Throws InputError when it cannot write.
void append_csv_row(const std::string& path, const std::string& reference, const std::string& test,
                    const std::string& mask, const nlohmann::json& all, const Verdict& verdict);

// The metric columns of the CSV file, in order.
const std::vector<std::string>& csv_columns();

} // namespace rt
