// Image files: EXR (float RGBA + AOVs) and PNG (8-bit sRGB) round trips, sRGB transfer functions, atomic
// writes and their failures.
#include "core/error.h"
#include "core/exr_header.h"
#include "core/png_chunks.h"
#include "core/image_io.h"
#include "core/input_limits.h"
#include "tests/core/temp_dir.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>

using rt::test::TempDir;

namespace {

// A small image with values beyond [0, 1], a hole of alpha and three AOVs.
rt::Image sample_image() {
    rt::Image img(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) img.at(x, y) = glm::vec4(0.1f * float(x), 2.5f - float(y), -0.25f, x == 1 ? 0.0f : 1.0f);
    rt::Aov& depth = img.add_aov("depth", {"Z"});
    for (std::size_t i = 0; i < depth.data.size(); ++i) depth.data[i] = 1.5f + float(i);
    rt::Aov& normal = img.add_aov("normal", {"X", "Y", "Z"});
    for (std::size_t i = 0; i < normal.data.size(); ++i) normal.data[i] = float(i % 3) - 1.0f + 0.125f * float(i);
    rt::Aov& uv = img.add_aov("uv", {"V", "U"});  // deliberately not alphabetical
    for (std::size_t i = 0; i < uv.data.size(); ++i) uv.data[i] = 0.01f * float(i);
    return img;
}

} // namespace

TEST_CASE("sRGB transfer functions match the standard's values", "[image_io]") {
    CHECK(rt::srgb_to_linear(0.5f) == Approx(0.21404).epsilon(1e-4));
    CHECK(rt::srgb_to_linear(0.0f) == 0.0f);
    CHECK(rt::srgb_to_linear(1.0f) == Approx(1.0f));
    CHECK(rt::srgb_to_linear(0.04045f) == Approx(0.0031308).epsilon(1e-3));  // the knee, both pieces agree
    CHECK(rt::linear_to_srgb(0.21404f) == Approx(0.5).epsilon(1e-4));
    CHECK(rt::linear_to_srgb(0.0031308f) == Approx(0.04045).epsilon(1e-3));
    for (int i = 0; i <= 255; ++i) {
        float c = float(i) / 255.0f;
        CHECK(rt::linear_to_srgb(rt::srgb_to_linear(c)) == Approx(c).margin(1e-5));
    }
}

TEST_CASE("EXR keeps float RGBA and every AOV exactly", "[image_io]") {
    TempDir dir;
    rt::Image img = sample_image();
    std::string path = dir.file("out.exr");
    rt::write_image(path, img);

    for (rt::Decode decode : {rt::Decode::linear, rt::Decode::as_stored}) {
        rt::Image back = rt::read_image(path, decode);  // float data: the same either way
        REQUIRE(back.width == 3);
        REQUIRE(back.height == 2);
        for (std::size_t i = 0; i < img.pixel_count(); ++i) CHECK(back.rgba[i] == img.rgba[i]);
        REQUIRE(back.aovs.size() == 3);
        for (const auto& [name, aov] : img.aovs) {
            REQUIRE(back.aovs.count(name) == 1);
            CHECK(back.aovs[name].channel_names == aov.channel_names);
            CHECK(back.aovs[name].data == aov.data);
        }
    }
}

TEST_CASE("PNG round trip is within 1/255 after sRGB encoding, clamped, opaque", "[image_io]") {
    TempDir dir;
    rt::Image img(4, 1);
    img.at(0, 0) = {0.0f, 0.21404f, 1.0f, 1.0f};
    img.at(1, 0) = {0.001f, 0.5f, 0.9f, 0.5f};
    img.at(2, 0) = {2.0f, -1.0f, 0.05f, 0.0f};  // clamped to [0, 1]; colour kept where alpha is 0
    img.at(3, 0) = {0.3f, 0.7f, 0.02f, 1.0f};
    std::string path = dir.file("out.png");
    rt::write_image(path, img);

    rt::Image stored = rt::read_image(path, rt::Decode::as_stored);
    rt::Image linear = rt::read_image(path, rt::Decode::linear);
    for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 3; ++c) {
            float expected = rt::linear_to_srgb(std::clamp(img.at(x, 0)[c], 0.0f, 1.0f));
            CHECK(stored.at(x, 0)[c] == Approx(expected).margin(0.5 / 255.0 + 1e-6));
            CHECK(rt::linear_to_srgb(linear.at(x, 0)[c]) == Approx(expected).margin(1.0 / 255.0));
        }
        CHECK(stored.at(x, 0).a == 1.0f);  // PNG is for looking at: written opaque RGB
    }
    CHECK(stored.at(1, 0).g == Approx(188.0 / 255.0));  // linear 0.5 is sRGB 0.7354, stored as 188
    CHECK(stored.at(2, 0).b > 0.0f);                    // colour kept where alpha is 0 (background shows)
}

TEST_CASE("Grey images become RGB with alpha 1, 8-bit data decoded from sRGB", "[image_io]") {
    TempDir dir;
    std::string path = dir.write("grey.pgm", "P2\n3 1\n255\n0 128 255\n");
    rt::Image img = rt::read_image(path, rt::Decode::linear);
    REQUIRE(img.width == 3);
    CHECK(img.at(0, 0) == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    float mid = rt::srgb_to_linear(128.0f / 255.0f);
    CHECK(img.at(1, 0).r == Approx(mid));
    CHECK(img.at(1, 0).g == Approx(mid));
    CHECK(img.at(1, 0).b == Approx(mid));
    CHECK(img.at(1, 0).a == 1.0f);
    CHECK(rt::read_image(path, rt::Decode::as_stored).at(1, 0).r == Approx(128.0f / 255.0f));
}

TEST_CASE("Writes are atomic and leave no temporary file", "[image_io]") {
    TempDir dir;
    rt::write_image(dir.file("a.png"), sample_image());
    rt::write_image(dir.file("a.exr"), sample_image());
    rt::write_file_atomic(dir.file("report.json"), "{\"ok\": true}\n");
    rt::write_file_atomic(dir.file("report.json"), "{\"ok\": false}\n");  // replaces
    CHECK(dir.entries() == std::vector<std::string>{"a.exr", "a.png", "report.json"});
    std::ifstream in(dir.file("report.json"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text == "{\"ok\": false}\n");
}

TEST_CASE("A failed write throws InputError naming the file and leaves nothing behind", "[image_io]") {
    TempDir dir;
    dir.write("blocker", "a file where a directory would have to be");
    for (const char* name : {"blocker/out.png", "blocker/out.exr", "blocker/report.txt"}) {
        std::string path = dir.file(name);
        try {
            if (std::string(name).ends_with(".txt")) rt::write_file_atomic(path, "text");
            else rt::write_image(path, sample_image());
            FAIL("no exception for " << path);
        } catch (const rt::InputError& e) {
            CHECK(e.file == path);
        }
    }
    // A target that cannot be replaced (a non-empty directory): the temporary file is removed again.
    std::filesystem::create_directories(dir.file("taken/inside"));
    CHECK_THROWS_AS(rt::write_file_atomic(dir.file("taken"), "text"), rt::InputError);
    CHECK_THROWS_AS(rt::write_image(dir.file("taken.png/x"), sample_image()), rt::InputError);
    CHECK(dir.entries() == std::vector<std::string>{"blocker", "taken"});
}

TEST_CASE("Unsupported extensions and missing files are the user's errors", "[image_io]") {
    TempDir dir;
    CHECK_THROWS_AS(rt::write_image(dir.file("out.jpg"), sample_image()), rt::InputError);
    CHECK(dir.entries().empty());
    try {
        rt::read_image(dir.file("missing.png"));
        FAIL("no exception");
    } catch (const rt::InputError& e) {
        CHECK(e.file == dir.file("missing.png"));
        CHECK_THAT(e.what(), Catch::Contains("no such file"));
    }
    std::string junk = dir.write("junk.png", "not a png at all");
    CHECK_THROWS_AS(rt::read_image(junk), rt::InputError);
}

namespace {

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Overwrites the little-endian int32 at `offset` of `bytes`.
void put_int32(std::string& bytes, std::size_t offset, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes[offset + std::size_t(i)] = char((value >> (8 * i)) & 0xff);
}

// Offset of the value of the attribute named `name` (after "name\0type\0" and its int32 size).
std::size_t attribute_value(const std::string& bytes, const std::string& name, const std::string& type) {
    std::size_t at = bytes.find(name + std::string(1, '\0') + type + std::string(1, '\0'));
    REQUIRE(at != std::string::npos);
    return at + name.size() + type.size() + 2 + 4;
}

// Reads `bytes` as an EXR; the InputError's message, or "" when it reads.
std::string read_error(const TempDir& dir, const std::string& bytes) {
    std::string path = dir.write("hostile.exr", bytes);
    try {
        rt::read_image(path);
        return "";
    } catch (const rt::InputError& e) {
        CHECK(e.file == path);
        return e.what();
    }
}

} // namespace

TEST_CASE("EXR headers that declare more than the file holds are refused before OpenEXR allocates it", "[image_io]") {
    TempDir dir;
    rt::write_image(dir.file("valid.exr"), sample_image());
    const std::string valid = read_bytes(dir.file("valid.exr"));
    REQUIRE_FALSE(rt::exr_header_problem(dir.file("valid.exr")));
    REQUIRE(rt::has_exr_magic(dir.file("valid.exr")));

    SECTION("an attribute whose size field exceeds the file (the fuzzer's 1.4 KB file that took 1.5 GB)") {
        std::string bytes = valid;
        put_int32(bytes, attribute_value(bytes, "compression", "compression") - 4, 1392509134u);
        CHECK_THAT(read_error(dir, bytes), Catch::Contains("attribute \"compression\" declares 1392509134 bytes"));
    }
    SECTION("a negative attribute size") {
        std::string bytes = valid;
        put_int32(bytes, attribute_value(bytes, "dataWindow", "box2i") - 4, 0xfffffff0u);
        CHECK_THAT(read_error(dir, bytes), Catch::Contains("declares -16 bytes"));
    }
    SECTION("a data window of 2^30 rows, whose chunk-offset table alone would be gigabytes") {
        std::string bytes = valid;
        put_int32(bytes, attribute_value(bytes, "dataWindow", "box2i") + 12, 1u << 30);
        CHECK_THAT(read_error(dir, bytes), Catch::Contains("chunk-offset table of"));
    }
    SECTION("a file cut inside its header") {
        CHECK_THAT(read_error(dir, valid.substr(0, attribute_value(valid, "dataWindow", "box2i") - 2)),
                   Catch::Contains("OpenEXR header"));
    }
    SECTION("a name longer than 255 bytes") {
        CHECK_THAT(read_error(dir, valid.substr(0, 8) + std::string(300, 'n')), Catch::Contains("longer than 255"));
    }
    SECTION("a PNG is not checked as an EXR") {
        rt::write_image(dir.file("a.png"), sample_image());
        CHECK_FALSE(rt::has_exr_magic(dir.file("a.png")));
        CHECK_FALSE(rt::exr_header_problem(dir.file("a.png")));
    }
}

// Overwrites the big-endian uint32 at `offset` of `bytes` (PNG's byte order).
void put_big_endian(std::string& bytes, std::size_t offset, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes[offset + std::size_t(i)] = char((value >> (8 * (3 - i))) & 0xff);
}

TEST_CASE("PNG chunks that declare more than the file holds are refused before libpng allocates them", "[image_io]") {
    // fuzz_compare's finding: a tEXt chunk declaring 1744830611 bytes in a 964-byte PNG made libpng allocate 1.7 GB.
    TempDir dir;
    rt::write_image(dir.file("valid.png"), sample_image());
    const std::string valid = read_bytes(dir.file("valid.png"));
    REQUIRE_FALSE(rt::png_chunk_problem(dir.file("valid.png")));
    const std::size_t ihdr_length = 8;  // the first chunk, IHDR, right after the signature
    REQUIRE(valid.substr(ihdr_length + 4, 4) == "IHDR");
    auto error_of = [&](const std::string& bytes) {
        const std::string path = dir.write("hostile.png", bytes);
        try {
            rt::read_image(path);
            return std::string();
        } catch (const rt::InputError& e) {
            CHECK(e.file == path);
            return std::string(e.what());
        }
    };
    SECTION("a chunk longer than the rest of the file") {
        std::string bytes = valid;
        put_big_endian(bytes, ihdr_length, 1744830611u);
        CHECK_THAT(error_of(bytes), Catch::Contains("PNG chunk IHDR at byte 8 declares 1744830611 bytes"));
    }
    SECTION("a chunk length over PNG's 2^31 - 1") {
        std::string bytes = valid;
        put_big_endian(bytes, ihdr_length, 0x80000000u);
        CHECK_THAT(error_of(bytes), Catch::Contains("declares 2147483648 bytes"));
    }
    SECTION("a file cut inside a chunk") {
        CHECK_THAT(error_of(valid.substr(0, valid.size() / 2)), Catch::Contains("PNG chunk"));
    }
    SECTION("an EXR is not checked as a PNG") {
        rt::write_image(dir.file("a.exr"), sample_image());
        CHECK_FALSE(rt::png_chunk_problem(dir.file("a.exr")));
    }
}

TEST_CASE("A wide one-row EXR is checked against the budget with OpenImageIO's 256-row read buffer", "[image_io]") {
    // fuzz_compare's finding: 983056 x 1 pixels passed the budget, and OpenImageIO then allocated 256 rows.
    TempDir dir;
    rt::Image wide(65536, 1);
    rt::write_image(dir.file("wide.exr"), wide);
    const std::uint64_t saved = rt::memory_budget();
    rt::set_memory_budget(std::uint64_t(64) << 20);  // 64 MiB: the rows are 2.6 MB, the band 256 MB
    CHECK_THROWS_WITH(rt::read_image(dir.file("wide.exr")), Catch::Contains("memory budget"));
    rt::set_memory_budget(std::uint64_t(1) << 30);
    CHECK(rt::read_image(dir.file("wide.exr")).width == 65536);
    rt::set_memory_budget(saved);
}
