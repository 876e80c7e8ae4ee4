#pragma once
// The co-simulation's configuration (docs/theory/cosim.md §2): one keyword file read by the FMU
// generator, the FMU and the FE side alike (the paper's choice), with the cards *COSIM_CONNECTION,
// *COSIM_HYDRAULIC_PORT, *COSIM_MECHANICAL_PORT and *COSIM_CONTROL. It is read with the LS-DYNA
// card reader (fixed, long and free format, comments, *INCLUDE, *PARAMETER); every error names
// the file and line. References into the FE deck (segment sets, parts, node sets) are checked by
// the FE side, which has the deck.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace koppla::cosim {

enum class PortKind : std::uint8_t { Hydraulic, Mechanical };
enum class Scheme : std::uint8_t { Exact, Lagged };

std::string_view toString(PortKind kind);
std::string_view toString(Scheme scheme);

struct ConnectionConfig {
    std::string host = "127.0.0.1";
    int port = 0;          // 0: not given (the FE side picks one, the FMU needs its parameter)
    double timeout = 30.0; // s, every read and the connect
    std::string token;     // shared secret, required when the FE side serves other hosts
    std::string where;     // file:line of the card ("" when the file has none)
};

struct PortConfig {
    PortKind kind = PortKind::Hydraulic;
    std::string name;      // FMU variables NAME.c, NAME.Zc, ...
    double symmetry = 1.0; // the FE model is 1/symmetry of the structure
    // Hydraulic: the wetted segments and the cavity region (on/off control) along regionAxis.
    int segmentSet = 0;
    bool region = false;
    std::array<double, 3> regionAxis{0.0, 0.0, 0.0};
    double regionMin = 0.0, regionMax = 0.0;
    // Card 3: the mechanical ports whose displacement moves MIN and MAX ("" : fixed), and where
    // that card is (for the errors found once every port is read).
    std::string regionMinPort, regionMaxPort, regionFollowWhere;
    // Mechanical: a part or a node set, the axis, the system side's position at the start.
    int part = 0, nodeSet = 0;
    std::array<double, 3> axis{1.0, 0.0, 0.0};
    double x0 = 0.0;       // m
    double friction = 0.0; // N s/m: the part's viscous friction along the axis (whole structure)
    bool cavitation = true; // hydraulic: the cavity cannot pull (p >= 0, HydraulicCylinderQ's rule)
    // The node's effort at the start time: a cavity's pressure P0 [Pa] (1e5), a part's force F0
    // [N] (0). The FMU's start values of NAME.c and NAME.p (NAME.f): what an importer that sets no
    // input before fmi2ExitInitializationMode (Hopsan's FMIWrapperQ) sends at t_0.
    double start = 0.0;
    std::string where;
};

struct ControlConfig {
    double dt = 0.0;    // s, the system step (the TLM delay of the cavities)
    double start = 0.0; // s
    double stop = 0.0;  // s
    Scheme scheme = Scheme::Exact;
    double historyInterval = 0.0; // s, of the coupling history (0: every system step)
    std::string where;
};

struct CosimConfig {
    std::filesystem::path file;
    std::vector<std::filesystem::path> files; // the file and its includes
    ConnectionConfig connection;
    std::vector<PortConfig> ports; // in the order written: the order of FMU variables and frames
    ControlConfig control;

    std::size_t count(PortKind kind) const;
    const PortConfig* find(std::string_view name) const;
};

// Reads and checks a configuration. Bad input is a koppla::Error "file:line: what (keyword *X,
// field NAME)".
CosimConfig readCosimConfig(const std::filesystem::path& path);

// The configuration as keyword text (free format, one card per line), read back by
// readCosimConfig to the same values. `withConnection` false leaves out *COSIM_CONNECTION: that
// text is what both sides hash (configHash), so host, port, timeout and token may differ.
std::string toKeywordText(const CosimConfig& config, bool withConnection = true);
// FNV-1a (64 bit) of toKeywordText(config, false): the HELLO frame carries it, both sides compare.
std::uint64_t configHash(const CosimConfig& config);

} // namespace koppla::cosim
