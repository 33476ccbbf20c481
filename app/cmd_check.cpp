// `rastertruth check SUITE.json [--junit FILE] [-o DIR] [--set k=v]... [--repeat N] [--attribute] [--case GLOB]...
// [--fail K=V]... [--warn K=V]... [--baseline DIR [--update-baseline]]`: runs every case of a CI suite
// (app/suite_load.h), or those whose name matches a --case glob, prints a table and a totals line, writes a JUnit
// XML file (app/junit.h; also when the suite itself is invalid, as one <error> case) and, with -o, each case's
// report and a summary (DIR/<case>/report.{json,html}, DIR/summary.json, DIR/summary.html). --set applies to
// every case after its own overrides (to try a change against the suite); --fail / --warn add thresholds and
// gates (app/gates.h) to every case. Each renderer warms up once and is timed N times per case; the table's
// seconds are the medians (raster's plus truth's), JUnit's the case's whole wall-clock time.
// --baseline DIR compares each case with its golden baseline (app/baseline.h): report.json gets "baseline" with
// the image metrics against it, and baseline.* / time.* gates are evaluated; --update-baseline writes the
// baseline instead (gates that compare with it are then not evaluated). Rules: docs/ci.md.
// --attribute splits each case's error between its effects as run --attribute does (app/attribution.h): in each
// report.json, in summary.json's "attribution" per case, and one console line per effect.
// Each case runs in a child process of its own (app/isolated.h): a case that crashes is its JUnit <error> (exit
// code 5) and the other cases still run. A case ended by SIGINT or SIGTERM ends the whole check the same way.
// Exit code: the worst case's (0, 1, 2; 4 for a case that could not run, 5 for one that crashed).
#include "app/attribution.h"
#include "app/reference.h"
#include "app/baseline.h"
#include "app/commands.h"
#include "app/comparison.h"
#include "app/exit_codes.h"
#include "app/gates.h"
#include "app/gl_renderer.h"
#include "app/gl_run.h"
#include "app/isolated.h"
#include "app/junit.h"
#include "app/report_html.h"
#include "app/report_json.h"
#include "app/run_outputs.h"
#include "app/scene_library.h"
#include "app/suite_load.h"
#include "app/threads.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/scene_load.h"
#include "core/timing.h"

#include <fmt/format.h>

#include <algorithm>
#include <csignal>
#include <fnmatch.h>
#include <filesystem>
#include <tuple>

namespace fs = std::filesystem;

namespace rt {

namespace {

struct CheckOptions {
    std::string suite;
    std::string junit_file;
    std::string out_dir;
    std::vector<std::string> sets;
    int threads = 0;
    int repeat = default_repeat;
    std::string renderer = "raster";  // the approximation each case compares with the truth
    std::string gl_device = "auto";
    bool attribute = false;  // --attribute: each effect's share of every case's error
    std::vector<std::string> case_globs;  // --case: run only the cases whose name matches one (fnmatch)
    std::vector<std::string> fail, warn;  // --fail / --warn: thresholds and gates added to every case
    std::string baseline_dir;             // --baseline
    bool update_baseline = false;         // --update-baseline: write the baseline instead of comparing with it
};

struct CaseOutcome {
    JUnitCase junit;  // seconds: the case's wall-clock time, repeats, comparison and files included
    nlohmann::json metrics = nlohmann::json::object();  // metrics.all of the case, {} when it could not run
    double median_seconds = 0.0;  // median render time, raster's plus truth's; 0 when it could not run
    nlohmann::json attribution = nullptr;  // attribution_summary_json with --attribute, else null
};

std::string threshold_lines(const Verdict& v) {
    std::string out;
    for (const ThresholdResult& r : v.results)
        out += fmt::format("{} {} {} {:g}: {}\n", r.held ? "ok" : "EXCEEDED", threshold_key(r.threshold),
                           r.threshold.severity == Severity::fail ? "fail" : "warn", r.threshold.limit,
                           r.present ? fmt::format("{:.6g}", r.value) : std::string("absent (optional)"));
    return out;
}

// The case's gates, evaluated against its baseline (read here, in the case's own process). With
// --update-baseline the gates that compare with the baseline are left out: it is being written.
std::vector<GateResult> evaluate_gates(const SuiteCase& c, const CheckOptions& o, const Comparison& cmp,
                                       nlohmann::json& report) {
    nlohmann::json baseline_report, images;
    GateInputs in{&report, nullptr, nullptr};
    if (!o.baseline_dir.empty() && !o.update_baseline) {
        const Baseline b = read_baseline(o.baseline_dir, c.name, o.renderer);
        images = baseline_image_metrics(b, o.renderer, cmp, cmp.metric_options.threshold);
        report["baseline"] = {{"dir", b.dir}, {"images", images}};
        baseline_report = b.report;
        in = {&report, &baseline_report, &images};
    }
    std::vector<GateResult> out;
    for (const Gate& g : c.gates)
        if (!(o.update_baseline && needs_baseline(g))) out.push_back(evaluate_gate(g, in));
    return out;
}

// The images a dashboard shows beside a case that warned or failed (with -o): its error map and both renders.
std::vector<std::string> attachments(const SuiteCase& c, const CheckOptions& o, int exit_code) {
    if (o.out_dir.empty() || exit_code < 1 || exit_code > 2) return {};
    const fs::path dir = fs::path(o.out_dir) / c.name;
    return {(dir / "error.png").string(), (dir / "raster.png").string(), (dir / "truth.png").string()};
}

Scene case_scene(const SuiteCase& c, const std::vector<std::string>& extra) {
    std::vector<Override> overrides;
    for (const std::string& s : c.sets) overrides.push_back(parse_override(s));
    for (const std::string& s : extra) overrides.push_back(parse_override(s));
    return load_scene(resolve_scene(c.scene), overrides);
}

CaseOutcome run_case(const SuiteCase& c, const CheckOptions& o, int threads) {
    const Clock::time_point start = Clock::now();
    CaseOutcome out{{c.name, 0.0, 0, "", {}}};
    try {
        Scene scene = case_scene(c, o.sets);
        Comparison cmp = run_comparison_with(o.renderer, scene, o.gl_device, o.repeat);
        out.median_seconds = (cmp.raster_timing.total.median + cmp.truth_timing.total.median) / 1000.0;
        nlohmann::json report = report_json(scene, cmp, RunInfo{c.sets, threads});
        label_approximation(report, o.renderer, o.gl_device);
        ReferenceRun reference;
        if (wants_supersampled(scene)) {
            reference = run_reference(scene, cmp, o.repeat);
            add_reference_json(cmp, reference, report);
        }
        Attribution a;
        if (o.attribute) {
            a = run_attribution(scene, cmp, o.repeat, {});
            report["attribution"] = attribution_json(cmp, a);
            out.attribution = attribution_summary_json(cmp, a);
        }
        const Verdict v = evaluate_thresholds(c.thresholds, report["metrics"]);
        const std::vector<GateResult> gates = evaluate_gates(c, o, cmp, report);
        report["check"] = check_json(v, gates);
        out.junit.exit_code = report["check"]["exit_code"].get<int>();
        if (!o.out_dir.empty())
            write_run_outputs((fs::path(o.out_dir) / c.name).string(), cmp, report, {o.attribute ? &a : nullptr, &scene, wants_supersampled(scene) ? &reference : nullptr});
        if (o.update_baseline) write_baseline(o.baseline_dir, c.name, o.renderer, cmp, report);
        out.junit.details = threshold_lines(v) + gate_lines(gates);
        out.junit.attachments = attachments(c, o, out.junit.exit_code);
        out.metrics = report["metrics"]["all"];
    } catch (const InputError& e) {
        out.junit.exit_code = exit_code::input_error;
        out.junit.details = e.what();
    } catch (const std::exception& e) {  // a bug in this case: reported as its <error>, the others still run
        out.junit.exit_code = exit_code::internal_error;
        out.junit.details = std::string("internal error: ") + e.what();
    } catch (...) {
        out.junit.exit_code = exit_code::internal_error;
        out.junit.details = "internal error: an unknown exception";
    }
    out.junit.seconds = ms_since(start) / 1000.0;
    return out;
}

nlohmann::json outcome_json(const CaseOutcome& c) {
    return {{"exit_code", c.junit.exit_code}, {"details", c.junit.details}, {"metrics", c.metrics},
            {"median_seconds", c.median_seconds}, {"attribution", c.attribution},
            {"attachments", c.junit.attachments}};
}

// The case in a child process; its outcome comes back as JSON. A child that died is an internal error naming
// how it died; one ended by SIGINT or SIGTERM (the user's ^C reaches the whole process group) ends the check.
CaseOutcome run_case_isolated(const SuiteCase& c, const CheckOptions& o, int threads) {
    const Clock::time_point start = Clock::now();
    IsolatedResult r = run_isolated([&] { return outcome_json(run_case(c, o, threads)).dump(); });
    if (r.signal == SIGINT || r.signal == SIGTERM) std::raise(r.signal);
    CaseOutcome out{{c.name, 0.0, exit_code::internal_error, "", {}}};
    if (r.finished) {
        const nlohmann::json j = nlohmann::json::parse(r.output);
        out.junit.exit_code = j["exit_code"].get<int>();
        out.junit.details = j["details"].get<std::string>();
        out.metrics = j["metrics"];
        out.median_seconds = j["median_seconds"].get<double>();
        out.attribution = j["attribution"];
        out.junit.attachments = j["attachments"].get<std::vector<std::string>>();
    } else {
        out.junit.details = "internal error: the case ended without a result, " + r.failure +
                            " (a bug: please report it); the other cases still ran\n";
    }
    out.junit.seconds = ms_since(start) / 1000.0;
    return out;
}

std::string cell(const nlohmann::json& m, const char* key) {
    return m.contains(key) && m[key].is_number() ? fmt::format("{:.4f}", m[key].get<double>()) : "-";
}

const char* verdict_label(int code) {
    return code == 0 ? "PASS" : code == 1 ? "WARN" : code == 2 ? "FAIL" : "ERROR";
}

// Width of the table's first column: the longest case name (at least "case"), so every row lines up.
std::size_t name_width(const Suite& suite) {
    std::size_t w = 4;
    for (const SuiteCase& c : suite.cases) w = std::max(w, c.name.size());
    return w;
}

// With --attribute, one line per attributed effect under the case's row: its RMSE alone and what exact removes.
void print_row(const CaseOutcome& c, std::size_t width) {
    fmt::print("{:<{}} {:<6} {:>8} {:>9} {:>8} {:>8.2f}\n", c.junit.name, width, verdict_label(c.junit.exit_code),
               cell(c.metrics, "ssim"), cell(c.metrics, "flip_mean"), cell(c.metrics, "rmse"), c.median_seconds);
    fmt::print("{}", attribution_lines(c.attribution, "  "));
    if (c.junit.exit_code == 0) return;
    fmt::print("{}", c.junit.details);
    if (!c.junit.details.empty() && c.junit.details.back() != '\n') fmt::print("\n");
}

nlohmann::json summary_json(const Suite& s, const std::vector<CaseOutcome>& cases, int worst) {
    nlohmann::json list = nlohmann::json::array();
    for (const CaseOutcome& c : cases)
        list.push_back({{"name", c.junit.name}, {"verdict", verdict_label(c.junit.exit_code)},
                        {"exit_code", c.junit.exit_code}, {"seconds", c.junit.seconds},
                        {"median_seconds", c.median_seconds}, {"metrics", c.metrics},
                        {"details", c.junit.details}});
    for (std::size_t i = 0; i < cases.size(); ++i)
        if (!cases[i].attribution.is_null()) list[i]["attribution"] = cases[i].attribution;
    return {{"suite", s.name}, {"suite_file", s.path}, {"exit_code", worst}, {"cases", list}};
}

std::string summary_html(const nlohmann::json& summary) {
    std::string rows;
    for (const auto& c : summary["cases"])
        rows += fmt::format("<tr><td><a href=\"{0}/report.html\">{0}</a></td><td>{1}</td><td>{2}</td><td>{3}</td>"
                            "<td>{4}</td><td><pre>{5}</pre></td></tr>\n",
                            html_escape(c["name"].get<std::string>()), html_escape(c["verdict"].get<std::string>()),
                            cell(c["metrics"], "ssim"), cell(c["metrics"], "flip_mean"), cell(c["metrics"], "rmse"),
                            html_escape(c["details"].get<std::string>()));
    return fmt::format("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rastertruth check: {0}"
                       "</title></head><body><h1>rastertruth check: {0}</h1>\n<table border=\"1\"><tr><th>case</th>"
                       "<th>verdict</th><th>ssim</th><th>flip_mean</th><th>rmse</th><th>thresholds</th></tr>\n{1}"
                       "</table></body></html>\n",
                       html_escape(summary["suite"].get<std::string>()), rows);
}

void write_summary(const CheckOptions& o, const nlohmann::json& summary) {
    if (o.out_dir.empty()) return;
    fs::create_directories(o.out_dir);
    write_file_atomic((fs::path(o.out_dir) / "summary.json").string(), summary.dump(2) + "\n");
    write_file_atomic((fs::path(o.out_dir) / "summary.html").string(), summary_html(summary));
}

void write_junit(const CheckOptions& o, const std::string& suite, const std::vector<JUnitCase>& cases) {
    if (o.junit_file.empty()) return;
    const fs::path parent = fs::path(o.junit_file).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    write_file_atomic(o.junit_file, junit_xml(suite, cases));
}

// The suite, or, when it cannot be read, a JUnit file with the reason as its one <error> case (so that a
// dashboard shows a broken suite rather than nothing) before the error goes on to exit 4.
Suite load_suite_for_junit(const CheckOptions& o) {
    try {
        return load_suite(o.suite);
    } catch (const InputError& e) {
        write_junit(o, fs::path(o.suite).stem().string(),
                    {JUnitCase{"suite", 0.0, exit_code::input_error, std::string(e.what()) + "\n", {}}});
        throw;
    }
}

// --fail and --warn, parsed once (a bad one is exit 4 before any case runs) and added to every case.
void add_command_line_thresholds(Suite& suite, const CheckOptions& o) {
    const GatesAndThresholds split = split_gates(o.fail, o.warn);
    std::vector<Threshold> thresholds;
    for (const auto& [texts, severity, option] : {std::tuple{&split.fail, Severity::fail, "--fail"},
                                                  std::tuple{&split.warn, Severity::warn, "--warn"}})
        for (const std::string& text : *texts) {
            const auto [key, value] = split_threshold_text(text, option);
            thresholds.push_back(parse_threshold(key + "=" + value, severity, option, mask_names()));
        }
    for (SuiteCase& c : suite.cases) {
        c.thresholds.insert(c.thresholds.end(), thresholds.begin(), thresholds.end());
        c.gates.insert(c.gates.end(), split.gates.begin(), split.gates.end());
    }
}

bool matches_any(const std::string& name, const std::vector<std::string>& globs) {
    for (const std::string& g : globs)
        if (fnmatch(g.c_str(), name.c_str(), 0) == 0) return true;
    return false;
}

// Keeps the cases --case selects (all without --case); none selected is an input error listing the names.
void select_cases(Suite& suite, const CheckOptions& o) {
    if (o.case_globs.empty()) return;
    std::string names;
    for (const SuiteCase& c : suite.cases) names += (names.empty() ? "" : ", ") + c.name;
    std::erase_if(suite.cases, [&](const SuiteCase& c) { return !matches_any(c.name, o.case_globs); });
    if (suite.cases.empty()) throw InputError(suite.path, "--case", "no case matches (cases: " + names + ")");
}

// A gate that compares with a baseline needs --baseline, one that reads the attribution --attribute: exit 4
// before any case runs. Whether a case has a supersampled reference is its scene's: its total_error gates are
// checked when it has run.
void require_gate_sources(const Suite& suite, const CheckOptions& o) {
    for (const SuiteCase& c : suite.cases)
        require_gate_sources(c.gates, GateSources{!o.baseline_dir.empty(), o.attribute, true}, suite.path);
}

// "6 cases in 12.3 s: 5 passed, 1 warned, 0 failed, 0 errors"
void print_totals(const std::vector<CaseOutcome>& cases) {
    int by_code[4] = {0, 0, 0, 0};
    double seconds = 0.0;
    for (const CaseOutcome& c : cases) {
        ++by_code[std::min(c.junit.exit_code, 3)];
        seconds += c.junit.seconds;
    }
    fmt::print("{} case{} in {:.1f} s: {} passed, {} warned, {} failed, {} errors\n", cases.size(),
               cases.size() == 1 ? "" : "s", seconds, by_code[0], by_code[1], by_code[2], by_code[3]);
}

int check(const CheckOptions& o) {
    if (o.attribute && o.renderer != "raster")
        throw InputError("", "--attribute", "attribution splits the raster's error between its effects; it cannot "
                                            "be used with --renderer " + o.renderer);
    Suite suite = load_suite_for_junit(o);
    for (const std::string& s : o.sets) parse_override(s);  // bad --set: exit 4 before any case runs
    add_command_line_thresholds(suite, o);
    select_cases(suite, o);
    require_gate_sources(suite, o);
    ThreadLimit limit(o.threads);
    const std::size_t width = name_width(suite);
    fmt::print("suite: {} ({} cases)\n{:<{}} {:<6} {:>8} {:>9} {:>8} {:>8}\n", suite.name, suite.cases.size(), "case",
               width, "result", "ssim", "flip_mean", "rmse", "seconds");
    std::vector<CaseOutcome> outcomes;
    int worst = 0;
    for (const SuiteCase& c : suite.cases) {
        outcomes.push_back(run_case_isolated(c, o, limit.threads()));
        print_row(outcomes.back(), width);
        worst = std::max(worst, outcomes.back().junit.exit_code);
    }
    std::vector<JUnitCase> junit;
    for (const CaseOutcome& c : outcomes) junit.push_back(c.junit);
    write_junit(o, suite.name, junit);
    write_summary(o, summary_json(suite, outcomes, worst));
    if (o.update_baseline) fmt::print("baseline written to {}\n", o.baseline_dir);
    print_totals(outcomes);
    fmt::print("{}\n", worst == 0 ? "PASS" : worst == 1 ? "WARNING" : worst == 2 ? "FAILURE" : "ERROR");
    return worst;
}

} // namespace

void add_check_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* cmd = app.add_subcommand("check", "Run a CI suite of scenes and thresholds; exit with the worst case's code");
    cmd->add_option("suite", options->suite, "Suite file (JSON), e.g. scenes/ci/suite.json")->required();
    cmd->add_option("--junit", options->junit_file, "Write a JUnit XML file for CI dashboards");
    cmd->add_option("-o,--out", options->out_dir, "Write each case's report and summary.{json,html} here")->check(non_empty_path());
    cmd->add_option("--set", options->sets, "Override a scene parameter in every case, KEY=VALUE (repeatable)")
        ->expected(1)
        ->take_all();
    cmd->add_option("--renderer", options->renderer, "The approximation each case compares with the truth")
        ->check(CLI::IsMember({"raster", "gl"}))
        ->capture_default_str();
    add_gl_device_option(*cmd, options->gl_device);
    cmd->add_option("--threads", options->threads, "Worker threads (0: all cores)")->capture_default_str();
    add_repeat_option(*cmd, options->repeat);
    cmd->add_flag("--attribute", options->attribute,
                  "Also split each case's error between its effects (report.json and summary.json \"attribution\"; "
                  "see run --attribute)");
    cmd->add_option("--case", options->case_globs, "Run only the cases whose name matches this glob (repeatable)")
        ->expected(1)
        ->take_all();
    cmd->add_option("--fail", options->fail,
                    "Add a fail threshold or gate to every case: METRIC=V, masks.NAME.METRIC=V, baseline.*, time.*, "
                    "attribution.* with --attribute (docs/ci.md)")
        ->expected(1)
        ->take_all();
    cmd->add_option("--warn", options->warn, "Add a warn threshold or gate to every case; keys as --fail")
        ->expected(1)
        ->take_all();
    auto* baseline = cmd->add_option("--baseline", options->baseline_dir,
                                     "Compare each case with its golden baseline in DIR/<case>/ (docs/ci.md)")
                         ->check(non_empty_path());
    cmd->add_flag("--update-baseline", options->update_baseline, "Write each case's baseline into --baseline DIR")
        ->needs(baseline);
    cmd->callback([options, &exit_code] { exit_code = check(*options); });
}

} // namespace rt
