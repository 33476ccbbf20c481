// The walk of OpenEXR headers described in exr_header.h. Sizes are in bytes; all arithmetic on declared values
// is in int64 or double, so that hostile values cannot wrap.
#include "core/exr_header.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

namespace rt {

namespace {

constexpr std::array<unsigned char, 4> exr_magic{0x76, 0x2f, 0x31, 0x01};
constexpr std::uint32_t tiled_flag = 0x200, multipart_flag = 0x1000;
constexpr std::size_t max_name_bytes = 255;  // attribute and type names, with the long-names flag

// What one part's header says about the size of its chunk-offset table.
struct PartLayout {
    std::int64_t width = 0, height = 0;      // of the data window, pixels
    int compression = 0;                     // OpenEXR's Compression enum
    std::int64_t tile_x = 0, tile_y = 0;     // tile size in pixels (tiled parts only)
    std::optional<std::int64_t> chunk_count; // the "chunkCount" attribute (multi-part files)
    bool tiled = false;
};

struct Reader {
    std::ifstream in;
    std::int64_t size = 0;  // of the file

    std::int64_t remaining() { return size - std::int64_t(in.tellg()); }

    // A nul-terminated name of at most max_name_bytes, or nothing when it is longer or the file ends.
    std::optional<std::string> name() {
        std::string s;
        for (char c; in.get(c);) {
            if (c == '\0') return s;
            if (s.size() == max_name_bytes) return std::nullopt;
            s += c;
        }
        return std::nullopt;
    }

    std::int64_t int32() {
        std::array<unsigned char, 4> b{};
        in.read(reinterpret_cast<char*>(b.data()), 4);
        return std::int32_t(std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                            std::uint32_t(b[3]) << 24);
    }
};

// Lines of a scanline part that one chunk holds, by compression (OpenEXR's table); unknown methods get the
// largest, so that the table's size is never overstated.
std::int64_t lines_per_chunk(int compression) {
    switch (compression) {
    case 0: case 1: case 2: return 1;    // NONE, RLE, ZIPS
    case 3: case 5: return 16;           // ZIP, PXR24
    case 4: case 6: case 7: case 8: return 32;  // PIZ, B44, B44A, DWAA
    default: return 256;                 // DWAB, and anything newer
    }
}

double ceil_div(std::int64_t a, std::int64_t b) { return double((a + b - 1) / b); }

// The chunks the part's offset table must list: its chunkCount, or for a single part the scanline blocks or
// the tiles of the first level (later levels only add to it). Zero when the header is not complete enough to
// tell: OpenEXR then reports the problem itself.
double chunk_count(const PartLayout& part) {
    if (part.chunk_count) return double(std::max<std::int64_t>(*part.chunk_count, 0));
    if (part.width <= 0 || part.height <= 0) return 0;
    if (!part.tiled) return ceil_div(part.height, lines_per_chunk(part.compression));
    if (part.tile_x <= 0 || part.tile_y <= 0) return 0;
    return ceil_div(part.width, part.tile_x) * ceil_div(part.height, part.tile_y);
}

// A name for a message: printable ASCII kept, other bytes as \xNN, at most 40 characters.
std::string printable(const std::string& name) {
    std::string out;
    for (unsigned char c : name.substr(0, 40)) {
        static const char hex[] = "0123456789abcdef";
        if (c >= 0x20 && c < 0x7f) out += char(c);
        else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
    return name.size() > 40 ? out + "..." : out;
}

// Reads the value of one attribute that the offset table depends on into `part`.
void read_layout_value(Reader& r, const std::string& name, const std::string& type, PartLayout& part) {
    if (name == "dataWindow" && type == "box2i") {
        std::int64_t x0 = r.int32(), y0 = r.int32(), x1 = r.int32(), y1 = r.int32();
        part.width = x1 - x0 + 1;
        part.height = y1 - y0 + 1;
    } else if (name == "compression" && type == "compression") {
        part.compression = r.in.get();
    } else if (name == "tiles" && type == "tiledesc") {
        part.tile_x = std::uint32_t(r.int32());
        part.tile_y = std::uint32_t(r.int32());
    } else if (name == "chunkCount" && type == "int") {
        part.chunk_count = r.int32();
    }
}

// Walks one header's attributes up to its terminating empty name. Nothing on success, else why not.
std::optional<std::string> read_part(Reader& r, PartLayout& part) {
    for (;;) {
        auto name = r.name();
        if (!name) return "an attribute name is longer than 255 bytes or the file ends inside it";
        if (name->empty()) return std::nullopt;
        auto type = r.name();
        if (!type) return "attribute \"" + printable(*name) + "\" has no type name";
        std::int64_t size = r.int32();
        if (!r.in) return "the file ends inside attribute \"" + printable(*name) + "\"";
        if (size < 0 || size > r.remaining())
            return "attribute \"" + printable(*name) + "\" declares " + std::to_string(size) + " bytes but " +
                   std::to_string(r.remaining()) + " remain in the file";
        std::int64_t value_start = r.in.tellg();
        read_layout_value(r, *name, *type, part);
        r.in.clear();
        r.in.seekg(value_start + size);
    }
}

// The headers of every part, in file order, or why they cannot be read.
std::optional<std::string> read_parts(Reader& r, bool multipart, bool tiled, std::vector<PartLayout>& parts) {
    do {
        if (multipart && r.in.peek() == '\0') break;  // the empty header that ends the list
        PartLayout part;
        part.tiled = tiled;
        if (auto why = read_part(r, part)) return why;
        parts.push_back(part);
    } while (multipart && r.in);
    if (multipart) r.in.get();
    return std::nullopt;
}

} // namespace

bool has_exr_magic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, 4> b{};
    in.read(reinterpret_cast<char*>(b.data()), 4);
    return in && b == exr_magic;
}

std::optional<std::string> exr_header_problem(const std::string& path) {
    if (!has_exr_magic(path)) return std::nullopt;
    std::error_code ec;
    Reader r{std::ifstream(path, std::ios::binary), std::int64_t(std::filesystem::file_size(path, ec))};
    if (ec) return std::nullopt;  // the reader reports it
    r.in.seekg(4);
    const std::uint32_t version = std::uint32_t(r.int32());
    std::vector<PartLayout> parts;
    if (auto why = read_parts(r, (version & multipart_flag) != 0, (version & tiled_flag) != 0, parts))
        return "OpenEXR header: " + *why;
    double table_bytes = 0;
    for (const PartLayout& part : parts) table_bytes += 8.0 * chunk_count(part);
    if (table_bytes > double(r.remaining()))
        return "OpenEXR header: its data window needs a chunk-offset table of " + std::to_string(std::int64_t(table_bytes)) +
               " bytes but " + std::to_string(r.remaining()) + " remain in the file";
    return std::nullopt;
}

} // namespace rt
