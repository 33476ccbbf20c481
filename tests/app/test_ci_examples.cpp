// The CI examples of docs/ci.md run as written: every `rastertruth check` line of docs/ci/github-actions.yml and
// docs/ci/gitlab-ci.yml, from a folder whose scenes/ is the repository's, passes and writes what the files'
// artefact and report steps name.
#include "tests/app/run_command.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <vector>

namespace fs = std::filesystem;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

const std::string binary_in_examples = "./build/app/rastertruth";

// The command lines of a CI file that run `rastertruth check`, without their YAML list marker or "run:".
std::vector<std::string> check_lines(const fs::path& file) {
    std::vector<std::string> out;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        const auto at = line.find(binary_in_examples + " check ");
        if (at != std::string::npos) out.push_back(line.substr(at));
    }
    return out;
}

int run_in(const fs::path& dir, std::string command) {
    command.replace(0, binary_in_examples.size(), RT_BINARY);
    const std::string shell = "cd '" + dir.string() + "' && " + command + " >out.txt 2>err.txt </dev/null";
    const int status = std::system(shell.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void check_example(const std::string& name) {
    const fs::path file = fs::path(RT_SOURCE_DIR) / "docs" / "ci" / name;
    const std::vector<std::string> lines = check_lines(file);
    REQUIRE(lines.size() == 1);
    const fs::path dir = temp_dir("ci-example-" + name);
    fs::create_directory_symlink(fs::path(RT_SOURCE_DIR) / "scenes", dir / "scenes");
    const int code = run_in(dir, lines[0]);
    INFO(lines[0] << "\n" << slurp(dir / "out.txt") << slurp(dir / "err.txt"));
    CHECK(code == 0);
    const std::string junit = slurp(dir / "rastertruth-out" / "junit.xml");
    CHECK(junit.find("tests=\"6\" failures=\"0\" errors=\"0\" skipped=\"0\"") != std::string::npos);
    CHECK(fs::exists(dir / "rastertruth-out" / "summary.html"));
    CHECK(fs::exists(dir / "rastertruth-out" / "fig15_11_shadow_mapping_128x96" / "report.html"));
    CHECK(slurp(dir / "out.txt").find("6 cases in ") != std::string::npos);
}

} // namespace

TEST_CASE("docs/ci/github-actions.yml: its check line passes against the repository's baseline", "[app][ci]") {
    check_example("github-actions.yml");
}

TEST_CASE("docs/ci/gitlab-ci.yml: its check line passes against the repository's baseline", "[app][ci]") {
    check_example("gitlab-ci.yml");
    const std::string yml = slurp(fs::path(RT_SOURCE_DIR) / "docs" / "ci" / "gitlab-ci.yml");
    CHECK(yml.find("junit: rastertruth-out/junit.xml") != std::string::npos);  // the report step reads that file
}
