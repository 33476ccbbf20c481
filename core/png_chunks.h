// A structural check of a PNG file's chunks before libpng reads it.
//
// libpng 1.6 (Debian 12, no user chunk limit) allocates a chunk's declared length before it reads the chunk: a
// tEXt chunk declaring 1.7 GB in a 964-byte file (found by fuzz_compare) costs 1.7 GB before the read fails. This
// walks the chunk list by the PNG specification's layout (W3C PNG, section 5.3): the 8-byte signature, then per
// chunk a 4-byte big-endian length, a 4-byte type, the data and a 4-byte CRC, until IEND. Nothing is allocated
// from a declared length; a chunk that runs past the end of the file is the problem.
#pragma once

#include <optional>
#include <string>

namespace rt {

// Why the PNG file at `path` cannot hold its chunks ("chunk tEXt at byte 107 declares 1744830611 bytes but 849
// remain"), or nothing when every chunk up to IEND (or the end of the file) fits. Files without PNG's signature
// give nothing.
std::optional<std::string> png_chunk_problem(const std::string& path);

} // namespace rt
