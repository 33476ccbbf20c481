// A structural check of an OpenEXR file's headers before OpenEXR reads it.
//
// OpenEXR 3.1 (Debian 12) allocates what a header declares before it checks that the file holds it: an
// attribute whose size field says 1.4 GB, or a data window whose chunk-offset table would be gigabytes, in a
// 1.4 KB file, costs 1.5 GB and seconds before it fails. No library call reads the header without those
// allocations, so this walks it by the file layout of "The OpenEXR File Layout" (openexr.com): magic number,
// version field, then per part a list of (name, type, int32 size, value) attributes ended by an empty name,
// then the chunk-offset table of 8 bytes per chunk. Nothing is allocated from a declared size.
#pragma once

#include <optional>
#include <string>

namespace rt {

// True when the file begins with OpenEXR's magic number 20000630 (bytes 76 2f 31 01).
bool has_exr_magic(const std::string& path);

// Why the OpenEXR file at `path` cannot be what its headers declare ("attribute \"x\" declares 1392509134
// bytes but 1327 remain"), or nothing when every attribute fits in the file and the chunk-offset table of
// each part's data window does too. Files without the magic number give nothing.
std::optional<std::string> exr_header_problem(const std::string& path);

} // namespace rt
