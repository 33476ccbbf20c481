#include "core/png_chunks.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>

namespace rt {
namespace {

constexpr std::array<unsigned char, 8> png_signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::int64_t max_chunk_length = 0x7fffffff;  // PNG: lengths are at most 2^31 - 1

std::uint32_t big_endian(const unsigned char* b) {
    return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]);
}

bool has_png_signature(std::ifstream& in) {
    std::array<unsigned char, 8> head{};
    in.read(reinterpret_cast<char*>(head.data()), head.size());
    return in.gcount() == std::streamsize(head.size()) && head == png_signature;
}

} // namespace

std::optional<std::string> png_chunk_problem(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in || !has_png_signature(in)) return std::nullopt;
    std::error_code ec;
    const std::int64_t size = std::int64_t(std::filesystem::file_size(path, ec));
    if (ec) return std::nullopt;  // the reader reports it
    for (std::int64_t at = 8; at + 8 <= size;) {
        unsigned char header[8];
        in.seekg(at);
        if (!in.read(reinterpret_cast<char*>(header), 8)) return std::nullopt;
        const std::int64_t length = big_endian(header);
        const std::string type(reinterpret_cast<const char*>(header + 4), 4);
        const std::int64_t remaining = size - at - 12;  // after this chunk's length, type and CRC
        if (length > max_chunk_length || length > remaining)
            return "PNG chunk " + type + " at byte " + std::to_string(at) + " declares " + std::to_string(length) +
                   " bytes but " + std::to_string(std::max<std::int64_t>(remaining, 0)) + " remain in the file";
        if (type == "IEND") return std::nullopt;
        at += 12 + length;
    }
    return std::nullopt;
}

} // namespace rt
