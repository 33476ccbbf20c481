#include "app/cli.h"

#include "app/build_info.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "compare/metrics.h"
#include "core/error.h"

#include <fmt/format.h>

#include <cstdio>

namespace rt {

namespace {

void build(CLI::App& app, int& exit_code) {
    app.require_subcommand(1);
    app.set_version_flag("--version", fmt::format("rastertruth {} ({})", build_info::version, build_info::commit));
    add_run_command(app, exit_code);
    add_render_command(app, exit_code);
    add_compare_command(app, exit_code);
    add_scenes_command(app, exit_code);
    add_check_command(app, exit_code);
    add_sweep_command(app, exit_code);
    add_sweep_merge_command(app, exit_code);
}

int report(const char* kind, const std::exception& e, int code) {
    std::fprintf(stderr, "rastertruth: %s%s\n", kind, e.what());
    return code;
}

} // namespace

int run_cli(int argc, char** argv) {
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
