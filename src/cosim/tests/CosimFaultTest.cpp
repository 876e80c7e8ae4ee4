// Faults of a coupled run (docs/theory/cosim.md §5): either side failing ends the other within the
// timeout with one clear message naming the cause, and the output written so far stays readable.
// The FE side runs on a thread (cosim::serve) or as a process (`koppla cosim serve`, killed on
// purpose); the system side is the generated FMU through koppla's importer, or a hand-made link
// client that misbehaves.

#include "CoupledRun.hpp"

#include "core/TextFile.hpp"
#include "cosim/StructureCoupling.hpp"
#include "fmi/Fmu.hpp"
#include "link/Connection.hpp"
#include "link/Listener.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace koppla::cosim {
namespace {

using namespace testing;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// The piston's configuration with a short timeout.
CosimConfig pistonConfig(double timeout = 1.0) {
    CosimConfig c = readCosimConfig(dataDir() / "piston_cosim.k");
    c.connection.timeout = timeout;
    return c;
}

// A port nobody listens on (bound, then released).
int freePort() {
    link::Listener l(0);
    return l.port();
}

// The FE side on a thread; its port once listening, its summary or error once done.
class ServerThread {
  public:
    ServerThread(const fs::path& deck, const CosimConfig& config, const fs::path& dir,
                 double timeout = 1.0)
        : _deck(dyna::readDeck(deck)) {
        ServeOptions so;
        so.outputDir = dir;
        so.port = 0;
        so.timeout = timeout;
        auto ready = _port.get_future();
        so.listening = [this](const std::string&, int p) { _port.set_value(p); };
        _thread = std::thread([this, config, so] {
            try {
                _summary = serve(_deck.model, config, so);
            } catch (const std::exception& e) {
                _error = e.what();
                _ended = Clock::now();
            }
        });
        port = ready.get();
    }
    ~ServerThread() {
        if (_thread.joinable()) _thread.join();
    }
    // Joins; the error message ("" if serve returned).
    std::string join() {
        _thread.join();
        return _error;
    }
    Clock::time_point ended() const { return _ended; }
    int port = 0;

  private:
    dyna::DeckResult _deck;
    std::promise<int> _port;
    std::thread _thread;
    ServeSummary _summary;
    std::string _error;
    Clock::time_point _ended;
};

link::Hello helloFor(const CosimConfig& c) {
    link::Hello h;
    h.configHash = configHash(c);
    h.client = "fault test";
    for (const auto& p : c.ports)
        h.ports.push_back({p.name, p.kind == PortKind::Hydraulic ? link::PortKind::Hydraulic
                                                                 : link::PortKind::Mechanical});
    h.dt = c.control.dt;
    h.start = c.control.start;
    h.stop = c.control.stop;
    return h;
}

link::Step stepOf(std::int64_t n, const CosimConfig& c, double cA = 1e5) {
    link::Step s;
    s.n = n;
    s.t = systemTime(c.control, n);
    s.c = {cA, 1e5, 0.0};
    s.Zc = {1e9, 1e9, 0.0};
    return s;
}

nlohmann::json summaryOf(const fs::path& dir) {
    return nlohmann::json::parse(readTextFile(dir / "summary.json"));
}

// The generated FMU of `config` through koppla's importer, pointed at `port`.
fs::path generated(const CosimConfig& config, const fs::path& dir) {
    generateCosimFmu(config, dir / "link.fmu");
    return dir / "link.fmu";
}

struct FmuClient {
    fmi::Fmu fmu;
    fmi::FmuInstance instance;
    FmuClient(const CosimConfig& config, const fs::path& dir, int port)
        : fmu(generated(config, dir)), instance(fmu.instantiate("link")) {
        instance.setupExperiment(config.control.start, config.control.stop);
        instance.setInteger(fmu.variable("port").valueReference, port);
        instance.enterInitializationMode();
    }
    // A fixed parameter, so it may still be set in initialization mode (FMI 2.0.5 §3.2.3).
    void setPort(int port) { instance.setInteger(fmu.variable("port").valueReference, port); }
};

TEST(CosimFaults, NoServerFailsTheInitializationWithinTheTimeout) {
    const fs::path dir = freshDir("fault_no_server");
    const int port = freePort();
    FmuClient client(pistonConfig(1.0), dir, port);
    const auto t0 = Clock::now();
    try {
        client.instance.exitInitializationMode();
        FAIL() << "connected to nobody";
    } catch (const Error& e) {
        const double s = secondsSince(t0);
        EXPECT_GE(s, 0.9);
        EXPECT_LT(s, 1.5);
        EXPECT_TRUE(contains(e.what(), fmt::format("127.0.0.1:{}", port))) << e.what();
        EXPECT_TRUE(contains(e.what(), "cannot connect")) << e.what();
    }
}

TEST(CosimFaults, HungServerTimesOutTheClient) {
    const fs::path dir = freshDir("fault_hung_server");
    link::Listener listener(0);
    // The client (its FMU generated and loaded) first: under the sanitizers that can take longer
    // than the server's accept timeout.
    FmuClient client(pistonConfig(1.0), dir, listener.port());
    std::thread hung([&] {
        link::Connection c = listener.accept(5.0);
        std::this_thread::sleep_for(std::chrono::seconds(2)); // reads nothing, answers nothing
    });
    const auto t0 = Clock::now();
    try {
        client.instance.exitInitializationMode();
        FAIL() << "no answer expected";
    } catch (const Error& e) {
        EXPECT_LT(secondsSince(t0), 1.5);
        EXPECT_TRUE(contains(e.what(), "no answer from")) << e.what();
        EXPECT_TRUE(contains(e.what(), "ACCEPT")) << e.what();
    }
    hung.join();
}

TEST(CosimFaults, GarbageFromTheServerIsAProtocolError) {
    const fs::path dir = freshDir("fault_garbage");
    link::Listener listener(0);
    FmuClient client(pistonConfig(2.0), dir, listener.port()); // first, as above
    std::thread garbage([&] {
        link::Connection c = listener.accept(5.0);
        (void)c.receive(5.0, "HELLO");
        // A frame with a bad magic: the client must refuse it, not read a length from it.
        std::vector<std::uint8_t> frame;
        link::encode(link::Reject{"x"}, frame);
        frame[0] = 'G';
        frame[1] = 'A';
        frame[2] = 'R';
        frame[3] = 'B';
        c.sendRaw(frame);
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    });
    try {
        client.instance.exitInitializationMode();
        FAIL() << "garbage accepted";
    } catch (const Error& e) {
        EXPECT_TRUE(contains(e.what(), "magic")) << e.what();
    }
    garbage.join();
}

// The FE side as a process, killed in the middle of the run: the system side's next step fails at
// once (not after the timeout) naming the peer.
TEST(CosimFaults, KilledFeProcessEndsTheSystemSidePromptly) {
    const fs::path dir = freshDir("fault_killed_fe");
    CosimConfig config = pistonConfig(10.0);
    writeTextFile(dir / "config.k", toKeywordText(config));
    std::vector<std::string> args = {KOPPLA_BINARY, "cosim",
                                     "serve",       (dataDir() / "piston.k").string(),
                                     "--config",    (dir / "config.k").string(),
                                     "-o",          (dir / "fe").string(),
                                     "--listen",    "127.0.0.1:0",
                                     "--port-file", (dir / "port").string(),
                                     "-q"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // The client's FMU is generated before the FE side starts waiting for it (that wait is
    // limited; generating can be slow under the sanitizers).
    FmuClient client(config, dir, 1); // its port once the FE side has one
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, KOPPLA_BINARY, nullptr, nullptr, argv.data(), environ), 0);
    int port = 0;
    for (int i = 0; i < 500 && port == 0; ++i) {
        std::ifstream in(dir / "port");
        if (!(in >> port)) port = 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GT(port, 0);
    client.setPort(port);
    client.instance.exitInitializationMode();
    const double dt = config.control.dt;
    for (int n = 0; n < 100; ++n) ASSERT_TRUE(client.instance.doStep(n * dt, dt));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const auto t0 = Clock::now();
    try {
        client.instance.doStep(100 * dt, dt);
        FAIL() << "stepped with a dead FE side";
    } catch (const Error& e) {
        EXPECT_LT(secondsSince(t0), 0.5);
        EXPECT_TRUE(contains(e.what(), fmt::format("127.0.0.1:{}", port))) << e.what();
        EXPECT_TRUE(contains(e.what(), "closed the connection")) << e.what();
    }
}

// The system side dying (its connection closing) ends the FE side at once: status "failed", the
// coupling history holds every step done, glstat is complete.
TEST(CosimFaults, ClosedClientEndsTheFeSideWithItsOutputKept) {
    const fs::path dir = freshDir("fault_closed_client");
    const CosimConfig config = pistonConfig(5.0);
    ServerThread server(dataDir() / "piston.k", config, dir, 5.0);
    {
        link::Connection c =
            link::Connection::connect("127.0.0.1", std::uint16_t(server.port), 2.0);
        c.send(helloFor(config));
        ASSERT_TRUE(std::holds_alternative<link::Accept>(c.receive(2.0, "ACCEPT")));
        for (int n = 0; n <= 50; ++n) {
            c.send(stepOf(n, config));
            ASSERT_TRUE(std::holds_alternative<link::Result>(c.receive(2.0, "RESULT")));
        }
    } // closed without BYE
    const auto t0 = Clock::now();
    const std::string error = server.join();
    EXPECT_LT(std::chrono::duration<double>(server.ended() - t0).count(), 0.5);
    EXPECT_TRUE(contains(error, "closed the connection")) << error;
    const auto s = summaryOf(dir);
    EXPECT_EQ(s["status"], "failed");
    EXPECT_TRUE(contains(s["error"].get<std::string>(), "closed the connection"));
    EXPECT_EQ(s["steps"], 50);
    const Table history = readCsv(dir / "coupling.csv");
    EXPECT_EQ(history.rowCount(), 51u);
    EXPECT_GE(readCsv(dir / "glstat.csv").rowCount(), 1u);
}

TEST(CosimFaults, HungClientTimesOutTheFeSide) {
    const fs::path dir = freshDir("fault_hung_client");
    const CosimConfig config = pistonConfig(1.0);
    ServerThread server(dataDir() / "piston.k", config, dir, 1.0);
    link::Connection c = link::Connection::connect("127.0.0.1", std::uint16_t(server.port), 2.0);
    c.send(helloFor(config));
    ASSERT_TRUE(std::holds_alternative<link::Accept>(c.receive(2.0, "ACCEPT")));
    c.send(stepOf(0, config));
    ASSERT_TRUE(std::holds_alternative<link::Result>(c.receive(2.0, "RESULT")));
    const auto t0 = Clock::now(); // then nothing
    const std::string error = server.join();
    const double waited = std::chrono::duration<double>(server.ended() - t0).count();
    EXPECT_GE(waited, 0.9);
    EXPECT_LT(waited, 1.5);
    EXPECT_TRUE(contains(error, "no answer from") && contains(error, "STEP")) << error;
    EXPECT_EQ(summaryOf(dir)["status"], "failed");
}

TEST(CosimFaults, SecondClientIsRejectedAndAWrongConfigurationToo) {
    const fs::path dir = freshDir("fault_second_client");
    const CosimConfig config = pistonConfig(2.0);
    ServerThread server(dataDir() / "piston.k", config, dir, 2.0);
    link::Connection first =
        link::Connection::connect("127.0.0.1", std::uint16_t(server.port), 2.0);
    first.send(helloFor(config));
    ASSERT_TRUE(std::holds_alternative<link::Accept>(first.receive(2.0, "ACCEPT")));
    link::Connection second =
        link::Connection::connect("127.0.0.1", std::uint16_t(server.port), 2.0);
    second.send(helloFor(config));
    const link::Message m = second.receive(2.0, "ACCEPT");
    ASSERT_TRUE(std::holds_alternative<link::Reject>(m));
    EXPECT_TRUE(contains(std::get<link::Reject>(m).reason, "serves another client"))
        << std::get<link::Reject>(m).reason;
    first.send(stepOf(0, config));
    ASSERT_TRUE(std::holds_alternative<link::Result>(first.receive(2.0, "RESULT")));
    first.send(link::Bye{});
    EXPECT_EQ(server.join(), "");
    EXPECT_EQ(summaryOf(dir)["status"], "completed");

    // A client with another configuration is turned away with the reason.
    const fs::path dir2 = freshDir("fault_wrong_config");
    ServerThread other(dataDir() / "piston.k", config, dir2, 2.0);
    link::Connection c = link::Connection::connect("127.0.0.1", std::uint16_t(other.port), 2.0);
    link::Hello wrong = helloFor(config);
    wrong.configHash ^= 1;
    c.send(wrong);
    const link::Message r = c.receive(2.0, "ACCEPT");
    ASSERT_TRUE(std::holds_alternative<link::Reject>(r));
    EXPECT_TRUE(contains(std::get<link::Reject>(r).reason, "configuration"))
        << std::get<link::Reject>(r).reason;
    EXPECT_TRUE(contains(other.join(), "rejected the client"));
}

// An FE instability (an absurd pressure turns the bar's first element inside out) goes to the
// client as ERROR with the FE side's message; the FE side's files stay readable.
TEST(CosimFaults, FeInstabilityReachesTheClient) {
    const fs::path dir = freshDir("fault_instability");
    const CosimConfig config = readCosimConfig(dataDir() / "bar_cosim.k");
    ServerThread server(dataDir() / "bar.k", config, dir, 2.0);
    link::Connection c = link::Connection::connect("127.0.0.1", std::uint16_t(server.port), 2.0);
    c.send(helloFor(config));
    ASSERT_TRUE(std::holds_alternative<link::Accept>(c.receive(2.0, "ACCEPT")));
    link::Message answer;
    for (int n = 0; n < 200; ++n) {
        link::Step s;
        s.n = n;
        s.t = systemTime(config.control, n);
        s.c = {1e16};
        s.Zc = {0.0};
        c.send(s);
        answer = c.receive(2.0, "RESULT");
        if (!std::holds_alternative<link::Result>(answer)) break;
    }
    ASSERT_TRUE(std::holds_alternative<link::ErrorMessage>(answer));
    EXPECT_TRUE(contains(std::get<link::ErrorMessage>(answer).text, "instability"))
        << std::get<link::ErrorMessage>(answer).text;
    const std::string error = server.join();
    EXPECT_TRUE(contains(error, "instability")) << error;
    const auto s = summaryOf(dir);
    EXPECT_EQ(s["status"], "failed");
    EXPECT_GE(readCsv(dir / "coupling.csv").rowCount(), 1u);
}

// A configuration with a token: a client without it is turned away; serving another address than
// loopback without a token is refused before listening.
TEST(CosimFaults, TokenIsRequiredAndChecked) {
    const fs::path dir = freshDir("fault_token");
    CosimConfig config = pistonConfig(2.0);
    config.connection.token = "s3cret";
    ServerThread server(dataDir() / "piston.k", config, dir, 2.0);
    link::Connection c = link::Connection::connect("127.0.0.1", std::uint16_t(server.port), 2.0);
    c.send(helloFor(config)); // without the token
    const link::Message r = c.receive(2.0, "ACCEPT");
    ASSERT_TRUE(std::holds_alternative<link::Reject>(r));
    EXPECT_EQ(std::get<link::Reject>(r).reason, "wrong token");
    EXPECT_TRUE(contains(server.join(), "wrong token"));

    const dyna::DeckResult deck = dyna::readDeck(dataDir() / "piston.k");
    ServeOptions so;
    so.outputDir = freshDir("fault_no_token");
    so.address = "0.0.0.0";
    so.port = 0;
    try {
        serve(deck.model, pistonConfig(1.0), so);
        FAIL() << "served other hosts without a token";
    } catch (const Error& e) {
        EXPECT_TRUE(contains(e.what(), "needs a token")) << e.what();
    }
}

} // namespace
} // namespace koppla::cosim
