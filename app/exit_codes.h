// The command's exit codes, as OpenImageIO's idiff defines them, so scripts written for idiff work unchanged.
#pragma once

namespace rt::exit_code {
inline constexpr int pass = 0;           // images within the thresholds (or no thresholds were given)
inline constexpr int warning = 1;        // a warn threshold was exceeded
inline constexpr int failure = 2;        // a fail threshold was exceeded
inline constexpr int size_mismatch = 3;  // the two images differ in size
inline constexpr int input_error = 4;    // a file or input error: missing/unreadable file, bad JSON, bad key or value, bad flags
inline constexpr int internal_error = 5;  // a bug of ours (a broken invariant): please report it
} // namespace rt::exit_code
