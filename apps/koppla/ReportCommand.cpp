#include "ReportCommand.hpp"

#include "Terminal.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"
#include "report/Report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <map>
#include <filesystem>
#include <limits>
#include <memory>

namespace koppla::app {

namespace {

struct ReportOptions {
    std::vector<std::string> files;
    std::vector<std::string> signals;
    std::string title;
    std::string output = "report.html";
    std::string summary;
    long long maxPoints = 1'000'000;
    bool quiet = false;
    double windowAt = std::numeric_limits<double>::quiet_NaN();
    double window = 1e-3;
    std::string select; // COLUMN=VALUE: only the rows with that value (one element of elout.csv)
};

// The SI units a writer declared for the columns of `path`: the "units" of the run summary beside
// it (summary.json in its folder, as `cosim run` and `fe run` write, or STEM.json, as `system run`
// and `fmu run` write), keyed by the file's name. koppla's CSVs carry no units themselves.
std::map<std::string, std::string> declaredUnits(const std::filesystem::path& path) {
    std::map<std::string, std::string> units;
    const std::string name = path.filename().string();
    for (const auto& summary : {path.parent_path() / "summary.json",
                                path.parent_path() / (path.stem().string() + ".json")}) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(summary, ec)) continue;
        try {
            const nlohmann::json j = nlohmann::json::parse(readTextFile(summary));
            if (!j.contains("units") || !j["units"].is_object() || !j["units"].contains(name)) continue;
            for (const auto& [column, unit] : j["units"][name].items())
                if (unit.is_string()) units[column] = unit.get<std::string>();
            return units;
        } catch (const std::exception&) {
            // not a koppla summary: no units from it
        }
    }
    return units;
}

// Keeps the rows whose column `name` equals `value` (--select).
void selectRows(Table& t, const std::string& spec, const std::string& source) {
    const auto eq = spec.find('=');
    KOPPLA_CHECK(eq != std::string::npos && eq > 0, "--select: COLUMN=VALUE, got '{}'", spec);
    const std::string name = spec.substr(0, eq);
    const std::string text = spec.substr(eq + 1);
    char* end = nullptr;
    const double number = std::strtod(text.c_str(), &end);
    KOPPLA_CHECK(!text.empty() && end && *end == '\0', "--select: '{}' is not a number", text);
    const std::optional<double> value = number;
    const auto col = t.find(name);
    KOPPLA_CHECK(col.has_value(), "{}: --select: no column '{}'", source, name);
    const std::vector<double> key = t.columns[*col];
    for (auto& c : t.columns) {
        std::size_t w = 0;
        for (std::size_t i = 0; i < c.size(); ++i)
            if (key[i] == *value) c[w++] = c[i];
        c.resize(w);
    }
    KOPPLA_CHECK(t.rowCount() > 0, "{}: --select: no row has {} = {}", source, name, *value);
}

void reportCommand(const ReportOptions& o) {
    const auto wall0 = std::chrono::steady_clock::now();
    KOPPLA_CHECK(o.maxPoints >= 4, "--max-points: at least 4, got {}", o.maxPoints);
    std::vector<report::ResultFile> files;
    for (const auto& path : o.files) {
        report::ResultFile f;
        f.source = path;
        f.label = std::filesystem::path(path).filename().string();
        f.table = readCsv(path);
        f.units = declaredUnits(path);
        if (!o.select.empty()) selectRows(f.table, o.select, path);
        files.push_back(std::move(f));
    }
    // Two runs saved under the same name in different folders: the legend needs the folders.
    if (files.size() == 2 && files[0].label == files[1].label)
        for (auto& f : files) f.label = f.source;

    std::vector<std::string> warnings;
    const Logger printer = stderrLogger(false);
    const Logger logger([&](LogLevel level, std::string_view message) {
        if (level == LogLevel::Warning) warnings.emplace_back(message);
        printer.log(level, message);
    });
    report::Options options;
    options.title = o.title;
    options.windowAt = o.windowAt;
    options.window = o.window;
    options.signals = o.signals;
    options.maxPointsPerSeries = std::size_t(o.maxPoints);
    const report::Report r = report::buildReport(files, options, logger);
    writeTextFile(o.output, r.html);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    if (!o.summary.empty()) {
        nlohmann::json j;
        j["output"] = o.output;
        j["bytes"] = r.html.size();
        j["title"] = r.title;
        j["files"] = nlohmann::json::array();
        for (const auto& f : files)
            j["files"].push_back(
                {{"path", f.source}, {"label", f.label}, {"rows", f.table.rowCount()}});
        j["plots"] = nlohmann::json::array();
        for (const auto& p : r.plots) {
            nlohmann::json series = nlohmann::json::array();
            for (const auto& s : p.series)
                series.push_back({{"file", s.file}, {"rows", s.rows}, {"points", s.points}});
            j["plots"].push_back(
                {{"signal", p.signal}, {"axis_label", p.axisLabel}, {"series", series}});
        }
        j["warnings"] = warnings;
        j["wall_seconds"] = wall;
        writeTextFile(o.summary, j.dump(2) + "\n");
    }
    if (!o.quiet) {
        std::vector<std::string> fileText, plotText;
        for (const auto& f : files)
            fileText.push_back(fmt::format("{} ({} samples)", f.label, f.table.rowCount()));
        for (const auto& p : r.plots)
            plotText.push_back(
                p.series.size() == files.size()
                    ? p.signal
                    : fmt::format("{} ({} of {} files)", p.signal, p.series.size(), files.size()));
        fmt::print("report      {} ({:.2f} MB, self-contained: open it in a browser)\n", o.output,
                   double(r.html.size()) / 1e6);
        fmt::print("files       {}\n", fmt::join(fileText, ", "));
        fmt::print("plots       {}\n", fmt::join(plotText, ", "));
    }
}

} // namespace

void addReportCommand(CLI::App& app) {
    auto o = std::make_shared<ReportOptions>();
    auto* cmd = app.add_subcommand(
        "report", "Plot results CSV files (one, or two overlaid) as one self-contained HTML page");
    cmd->add_option(
           "results", o->files,
           "Results CSV (time, then Component#Port#Variable columns); a second one is overlaid")
        ->required()
        ->expected(1, 2);
    cmd->add_option("--signal", o->signals,
                    "Column to plot, repeatable (default: x_piston#out#Value, x_valve#out#Value, "
                    "p_A#out#Value, p_C#out#Value)")
        ->allow_extra_args(false) // `--signal X b.csv`: b.csv is the second file, not a signal
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--title", o->title, "Page title (default: koppla report: the file names)");
    cmd->add_option("-o,--output", o->output, "The HTML page (default report.html)");
    cmd->add_option("--max-points", o->maxPoints,
                    "Longer series are reduced to this many samples (minimum and maximum of "
                    "blocks) in the page");
    cmd->add_option("--summary", o->summary, "Write a JSON summary here");
    cmd->add_option("--window-at", o->windowAt,
                    "Open the page on the window around this time, s (the paper's Figure 8: a p_A "
                    "peak; default: the whole run)");
    cmd->add_option("--window", o->window, "The window's width, s (default 1e-3)");
    cmd->add_option("--select", o->select,
                    "COLUMN=VALUE: plot only the rows with that value, e.g. element=12409 for one "
                    "element of an FE history (elout.csv)");
    cmd->add_flag("-q,--quiet", o->quiet, "No summary on stdout");
    cmd->callback([o] { reportCommand(*o); });
}

} // namespace koppla::app
