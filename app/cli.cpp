#include "app/cli.h"

#include "app/build_info.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "compare/metrics.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/temp_files.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstdio>

namespace rt {

namespace {

// "4G", "512M", "64k" or a plain number of bytes (binary multiples) -> bytes.
std::uint64_t parse_bytes(const std::string& text) {
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        throw CLI::ValidationError("--max-memory", "expected bytes, e.g. 4G, 512M or 1000000, got \"" + text + "\"");
    }
    std::string unit = text.substr(used);
    double scale = unit.empty() ? 1.0 : unit == "k" || unit == "K" ? 0x1p10 : unit == "M" ? 0x1p20 : unit == "G" ? 0x1p30
                   : unit == "T" ? 0x1p40 : 0.0;
    if (!(scale > 0.0) || !(value * scale >= 1.0) || !(value * scale < 0x1p63))
        throw CLI::ValidationError("--max-memory", "expected bytes, e.g. 4G, 512M or 1000000, got \"" + text + "\"");
    return std::uint64_t(value * scale);
}

// --max-memory, before or after the subcommand: the budget each image, texture or map must fit in.
void add_memory_option(CLI::App& app) {
    app.fallthrough();
    app.add_option_function<std::string>("--max-memory", [](const std::string& s) { set_memory_budget(parse_bytes(s)); },
                                         fmt::format("Largest single image, texture or map to allocate, bytes (4G, "
                                                     "512M; default a quarter of physical memory: {})",
                                                     byte_text(double(default_memory_budget()))))
        ->trigger_on_parse();
}

void build(CLI::App& app, int& exit_code) {
    app.require_subcommand(1);
    add_memory_option(app);
    app.set_version_flag("--version", fmt::format("rastertruth {} ({})", build_info::version, build_info::commit));
    add_run_command(app, exit_code);
    add_render_command(app, exit_code);
    add_compare_command(app, exit_code);
    add_scenes_command(app, exit_code);
    add_check_command(app, exit_code);
    add_sweep_command(app, exit_code);
    add_sweep_merge_command(app, exit_code);
    add_figures_command(app, exit_code);
    add_schema_command(app, exit_code);
}

int report(const char* kind, const std::exception& e, int code) {
    std::fprintf(stderr, "rastertruth: %s%s\n", kind, e.what());
    return code;
}

} // namespace

int run_cli(int argc, char** argv) {
    remove_temp_files_on_signal();
    CLI::App app{"rastertruth: how wrong is each real-time texture-mapping technique of Gortler's chapter 15?"};
    int exit_code = exit_code::pass;
    build(app, exit_code);
    try {
        app.parse(argc, argv);
        return exit_code;
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);  // prints help, version or the usage error
        return code == 0 ? exit_code::pass : exit_code::input_error;
    } catch (const SizeMismatch& e) {
        return report("", e, exit_code::size_mismatch);
    } catch (const InputError& e) {
        return report("", e, exit_code::input_error);
    } catch (const std::exception& e) {
        return report("internal error: ", e, exit_code::internal_error);
    }
}

} // namespace rt
