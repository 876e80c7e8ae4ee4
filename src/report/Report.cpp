#include "report/Report.hpp"

#include "core/Error.hpp"
#include "report/Assets.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>

namespace koppla::report {

using Json = nlohmann::ordered_json;

const std::vector<std::string>& defaultSignals() {
    static const std::vector<std::string> signals{"x_piston#out#Value", "x_valve#out#Value",
                                                  "p_A#out#Value", "p_C#out#Value"};
    return signals;
}

DisplayUnit displayUnit(std::string_view signal, std::string_view unit) {
    struct Known {
        std::string_view variable, unit, displayUnit;
        double scale;
    };
    // koppla's node variables (src/tlm/Node.cpp) in SI; hydraulic engineers read pressures in
    // MPa, strokes in mm, flows in L/min and impact forces in kN. WaveVariable and
    // CharImpedance have different units in hydraulic and mechanic nodes and stay unlabelled.
    static constexpr Known known[] = {
        {"Pressure", "Pa", "MPa", 1e-6},
        {"Flow", "m^3/s", "L/min", 6e4},
        {"Position", "m", "mm", 1e3},
        {"Velocity", "m/s", "m/s", 1.0},
        {"Force", "N", "kN", 1e-3},
        {"Temperature", "K", "K", 1.0},
        {"HeatFlow", "W", "W", 1.0},
        {"EquivalentMass", "kg", "kg", 1.0},
        {"AngularVelocity", "rad/s", "rad/s", 1.0},
        {"Torque", "N m", "N m", 1.0},
        {"Angle", "rad", "rad", 1.0},
        {"EquivalentInertia", "kg m^2", "kg m^2", 1.0},
    };
    DisplayUnit d;
    const auto hash = signal.rfind('#');
    if (hash != std::string_view::npos) {
        const auto variable = signal.substr(hash + 1);
        for (const auto& k : known) {
            if (k.variable != variable) continue;
            d.quantity = k.variable;
            d.unit = k.unit;
            d.displayUnit = k.displayUnit;
            d.scale = k.scale;
            d.axisLabel = fmt::format("{} [{}]", k.variable, k.displayUnit);
            return d;
        }
    }
    // A declared SI unit: the same display units as the node variables'.
    struct ByUnit {
        std::string_view unit, displayUnit;
        double scale;
    };
    static constexpr ByUnit byUnit[] = {
        {"Pa", "MPa", 1e-6}, {"m^3/s", "L/min", 6e4}, {"m", "mm", 1e3}, {"N", "kN", 1e-3},
    };
    if (!unit.empty() && unit != "-" && unit != "1") {
        d.unit = unit;
        d.displayUnit = unit;
        for (const auto& k : byUnit)
            if (k.unit == unit) {
                d.displayUnit = k.displayUnit;
                d.scale = k.scale;
            }
        d.axisLabel = fmt::format("{} [{}]", signal, d.displayUnit);
        return d;
    }
    d.axisLabel = std::string(signal);
    return d;
}

std::string base64(std::span<const unsigned char> bytes) {
    static constexpr char digits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const unsigned v = unsigned(bytes[i]) << 16 | unsigned(bytes[i + 1]) << 8 | bytes[i + 2];
        out += digits[v >> 18 & 63];
        out += digits[v >> 12 & 63];
        out += digits[v >> 6 & 63];
        out += digits[v & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        const unsigned v =
            unsigned(bytes[i]) << 16 | (rest == 2 ? unsigned(bytes[i + 1]) << 8 : 0u);
        out += digits[v >> 18 & 63];
        out += digits[v >> 12 & 63];
        out += rest == 2 ? digits[v >> 6 & 63] : '=';
        out += '=';
    }
    return out;
}

std::string escapeHtml(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

Reduced reduceMinMax(std::span<const double> time, std::span<const double> values,
                     std::size_t maxPoints) {
    KOPPLA_ASSERT(time.size() == values.size());
    KOPPLA_ASSERT(maxPoints >= 4);
    Reduced r;
    const std::size_t n = time.size();
    auto keep = [&](std::size_t i) {
        r.time.push_back(time[i]);
        r.values.push_back(values[i]);
    };
    if (n <= maxPoints) {
        r.time.assign(time.begin(), time.end());
        r.values.assign(values.begin(), values.end());
        return r;
    }
    const std::size_t blocks = (maxPoints - 2) / 2;
    const std::size_t inner = n - 2; // samples 1 .. n-2, split into `blocks` runs
    keep(0);
    for (std::size_t k = 0; k < blocks; ++k) {
        const std::size_t begin = 1 + k * inner / blocks;
        const std::size_t end = 1 + (k + 1) * inner / blocks;
        if (begin == end) continue;
        std::size_t lo = begin, hi = begin;
        for (std::size_t i = begin + 1; i < end; ++i) {
            if (values[i] < values[lo]) lo = i;
            if (values[i] > values[hi]) hi = i;
        }
        keep(std::min(lo, hi));
        if (lo != hi) keep(std::max(lo, hi));
    }
    keep(n - 1);
    return r;
}

namespace {

// The page decodes Float32Array/Float64Array views of these bytes, which are little-endian on
// every platform a browser runs on; so must this machine be.
static_assert(std::endian::native == std::endian::little);

template <typename T>
std::string encodeAs(std::span<const double> values) {
    std::vector<unsigned char> bytes(values.size() * sizeof(T));
    for (std::size_t i = 0; i < values.size(); ++i) {
        const T v = static_cast<T>(values[i]);
        std::memcpy(bytes.data() + i * sizeof(T), &v, sizeof(T));
    }
    return base64(bytes);
}

// Single precision halves the page when it shows the curve as well as double does: either every
// value converts exactly, or float's rounding error stays below 1e-5 of the signal's range (at
// least 10^5 levels between its extremes, far finer than any zoomed-in pixel).
bool singlePrecisionSuffices(std::span<const double> values) {
    bool exact = true;
    double lo = values.empty() ? 0.0 : values[0], hi = lo, maxAbs = 0.0;
    for (double v : values) {
        exact = exact && std::abs(v) <= FLT_MAX && double(float(v)) == v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        maxAbs = std::max(maxAbs, std::abs(v));
    }
    if (exact) return true;
    if (maxAbs > FLT_MAX) return false;
    const double worstError = maxAbs * 0x1p-24 + 0x1p-149;
    return worstError <= 1e-5 * (hi - lo);
}

Json encodeValues(std::span<const double> values) {
    Json j;
    if (singlePrecisionSuffices(values))
        j["f32"] = encodeAs<float>(values);
    else
        j["f64"] = encodeAs<double>(values);
    return j;
}

// A time column of equal steps (what a fixed-step simulation logs) goes in as start and step;
// "equal" to within 1e-6 of a step, far below what any zoom can show.
Json encodeTime(std::span<const double> t, double* uniformStep) {
    const std::size_t n = t.size();
    *uniformStep = 0.0;
    if (n >= 2) {
        const double step = (t[n - 1] - t[0]) / double(n - 1);
        bool uniform = step > 0.0;
        for (std::size_t i = 0; uniform && i < n; ++i)
            uniform = std::abs(t[i] - (t[0] + double(i) * step)) <= 1e-6 * step;
        if (uniform) {
            *uniformStep = step;
            Json j;
            j["uniform"] = {{"start", t[0]}, {"step", step}, {"count", n}};
            return j;
        }
    }
    Json j;
    j["f64"] = encodeAs<double>(t);
    return j;
}

std::string_view origin(const ResultFile& f) {
    return f.source.empty() ? f.label : f.source;
}

const std::vector<double>& timeOf(const ResultFile& f) {
    auto j = f.table.find("time");
    if (!j) j = f.table.find("Time");
    KOPPLA_CHECK(j.has_value(), "{}: no 'time' column", origin(f));
    const auto& t = f.table.columns[*j];
    KOPPLA_CHECK(!t.empty(), "{}: no samples", origin(f));
    for (std::size_t i = 1; i < t.size(); ++i)
        KOPPLA_CHECK(t[i] >= t[i - 1], "{}: time decreases at data row {} ({} s after {} s)",
                     origin(f), i + 1, t[i], t[i - 1]);
    return t;
}

std::string defaultTitle(const std::vector<ResultFile>& files) {
    std::string labels;
    for (std::size_t i = 0; i < files.size(); ++i) labels += (i ? " vs " : "") + files[i].label;
    return "koppla report: " + labels;
}

} // namespace

std::string reportPayload(const std::vector<ResultFile>& files, const Options& options,
                          const Logger& logger, std::vector<PlotInfo>* plotsOut) {
    KOPPLA_CHECK(!files.empty(), "koppla report: no result file given");
    KOPPLA_CHECK(options.maxPointsPerSeries >= 4, "maximum points per series: at least 4, got {}",
                 options.maxPointsPerSeries);
    Json notes = Json::array();
    auto warn = [&](const std::string& message) {
        logger.warning(message);
        notes.push_back(message);
    };

    std::vector<const std::vector<double>*> times;
    for (const auto& f : files) times.push_back(&timeOf(f));

    // Which signals, from which files.
    const bool named = !options.signals.empty();
    const auto& wanted = named ? options.signals : defaultSignals();
    std::vector<std::pair<std::string, std::vector<std::size_t>>> chosen;
    for (const auto& signal : wanted) {
        if (std::any_of(chosen.begin(), chosen.end(), [&](auto& c) { return c.first == signal; }))
            continue;
        std::vector<std::size_t> in;
        std::vector<std::string> without;
        for (std::size_t k = 0; k < files.size(); ++k) {
            const bool has = files[k].table.find(signal).has_value();
            KOPPLA_CHECK(has || !named, "{}: no column named '{}'", origin(files[k]), signal);
            if (has)
                in.push_back(k);
            else
                without.push_back(files[k].label);
        }
        if (in.empty()) {
            warn(fmt::format("{} has no column '{}' (a default signal): not plotted",
                             fmt::join(without, " and "), signal));
            continue;
        }
        if (!without.empty())
            warn(fmt::format("{} has no column '{}': plotted from {} only",
                             fmt::join(without, " and "), signal, files[in[0]].label));
        chosen.emplace_back(signal, std::move(in));
    }
    KOPPLA_CHECK(!chosen.empty(),
                 "{}: none of the default signals ({}) is there; name some with --signal",
                 origin(files[0]), fmt::join(defaultSignals(), ", "));

    double start = INFINITY, stop = -INFINITY;
    for (const auto* t : times) {
        start = std::min(start, t->front());
        stop = std::max(stop, t->back());
    }
    // Percussion runs last tenths of a second and their events a millisecond: time in ms unless
    // the run is long.
    const bool ms = stop - start <= 10.0;

    Json payload;
    payload["format"] = "koppla-report-1";
    payload["title"] = options.title.empty() ? defaultTitle(files) : options.title;
    payload["uplot"] = std::string(assets::uplotVersion());
    payload["time"] = {
        {"unit", ms ? "ms" : "s"}, {"scale", ms ? 1e3 : 1.0}, {"start", start}, {"stop", stop}};
    if (std::isfinite(options.windowAt)) {
        KOPPLA_CHECK(std::isfinite(options.window) && options.window > 0.0,
                     "report: the window must be positive, got {} s", options.window);
        KOPPLA_CHECK(options.windowAt >= start && options.windowAt <= stop,
                     "report: the window's centre {} s is outside the runs ({} to {} s)",
                     options.windowAt, start, stop);
        payload["window"] = {{"centre", options.windowAt}, {"width", options.window}};
    }
    Json jfiles = Json::array();
    Json jtimes = Json::array();
    for (std::size_t k = 0; k < files.size(); ++k) {
        double step = 0.0;
        jtimes.push_back(encodeTime(*times[k], &step));
        Json jf;
        jf["label"] = files[k].label;
        jf["rows"] = times[k]->size();
        jf["start"] = times[k]->front();
        jf["stop"] = times[k]->back();
        jf["step"] = step > 0.0 ? Json(step) : Json(nullptr);
        jfiles.push_back(std::move(jf));
    }

    std::vector<PlotInfo> plots;
    Json jplots = Json::array();
    for (const auto& [signal, in] : chosen) {
        std::string declared; // the first file that declares the column's unit
        for (std::size_t k : in)
            if (const auto it = files[k].units.find(signal); it != files[k].units.end() && declared.empty())
                declared = it->second;
        const DisplayUnit unit = displayUnit(signal, declared);
        PlotInfo info{signal, unit.axisLabel, {}};
        Json jp;
        jp["signal"] = signal;
        jp["quantity"] = unit.quantity;
        jp["unit"] = unit.unit;
        jp["displayUnit"] = unit.displayUnit;
        jp["scale"] = unit.scale;
        jp["axisLabel"] = unit.axisLabel;
        Json jseries = Json::array();
        for (std::size_t k : in) {
            const auto& t = *times[k];
            const auto& v = files[k].table.columns[*files[k].table.find(signal)];
            Json js;
            js["file"] = k;
            js["label"] = files[k].label;
            js["rows"] = t.size();
            if (t.size() > options.maxPointsPerSeries) {
                const Reduced r = reduceMinMax(t, v, options.maxPointsPerSeries);
                double ignored = 0.0;
                js["time"] = jtimes.size();
                jtimes.push_back(encodeTime(r.time, &ignored));
                js["points"] = r.time.size();
                js["values"] = encodeValues(r.values);
                info.series.push_back({k, t.size(), r.time.size()});
                warn(fmt::format("{}: '{}' has {} samples, reduced to {} for the page (the minimum "
                                 "and maximum of each block; peaks are kept)",
                                 files[k].label, signal, t.size(), r.time.size()));
            } else {
                js["time"] = k;
                js["points"] = t.size();
                js["values"] = encodeValues(v);
                info.series.push_back({k, t.size(), t.size()});
            }
            jseries.push_back(std::move(js));
        }
        jp["series"] = std::move(jseries);
        jplots.push_back(std::move(jp));
        plots.push_back(std::move(info));
    }
    payload["files"] = std::move(jfiles);
    payload["times"] = std::move(jtimes);
    payload["plots"] = std::move(jplots);
    payload["notes"] = std::move(notes);
    if (plotsOut) *plotsOut = std::move(plots);

    // '<', '>' and '&' appear only inside JSON strings; as \u escapes no name can close the
    // <script> element around the payload or open a comment in it.
    const std::string text = payload.dump(-1, ' ', false, Json::error_handler_t::replace);
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        if (c == '<')
            out += "\\u003c";
        else if (c == '>')
            out += "\\u003e";
        else if (c == '&')
            out += "\\u0026";
        else
            out += c;
    }
    return out;
}

std::string renderPage(std::string_view payloadJson, std::string_view title) {
    const std::map<std::string_view, std::string> values{
        {"TITLE", escapeHtml(title)},
        {"UPLOT_CSS", std::string(assets::uplotStyle())},
        {"PAGE_CSS", std::string(assets::pageStyle())},
        {"UPLOT_VERSION", escapeHtml(assets::uplotVersion())},
        {"UPLOT_LICENSE", std::string(assets::uplotLicense())},
        {"UPLOT_JS", std::string(assets::uplotScript())},
        {"DATA", std::string(payloadJson)},
        {"PAGE_JS", std::string(assets::pageScript())},
    };
    // One pass over the template: inserted text is never scanned for placeholders again.
    const std::string_view page = assets::pageTemplate();
    constexpr std::string_view open = "@KOPPLA_";
    std::string out;
    out.reserve(page.size() + payloadJson.size() + assets::uplotScript().size() + 4096);
    std::size_t pos = 0;
    for (;;) {
        const std::size_t at = page.find(open, pos);
        if (at == std::string_view::npos) break;
        const std::size_t end = page.find('@', at + open.size());
        KOPPLA_ASSERT(end != std::string_view::npos);
        const auto it = values.find(page.substr(at + open.size(), end - at - open.size()));
        KOPPLA_ASSERT(it != values.end());
        out += page.substr(pos, at - pos);
        out += it->second;
        pos = end + 1;
    }
    out += page.substr(pos);
    return out;
}

Report buildReport(const std::vector<ResultFile>& files, const Options& options,
                   const Logger& logger) {
    Report report;
    const std::string payload = reportPayload(files, options, logger, &report.plots);
    report.title = options.title.empty() ? defaultTitle(files) : options.title;
    report.html = renderPage(payload, report.title);
    return report;
}

} // namespace koppla::report
