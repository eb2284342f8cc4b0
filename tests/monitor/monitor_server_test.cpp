// The monitor's server without a browser: every request without the secret is refused and does
// nothing, a non-loopback address needs allow_remote, the stream carries the telemetry, viewers
// that stop reading hold up neither the hub nor Stop, and a gain change goes through
// change_gain's checks with field-named errors.

#include "seaforce/monitor/monitor_server.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "seaforce/core/config_error.hpp"
#include "seaforce/monitor/gain_change.hpp"
#include "seaforce/monitor/monitor_secret.hpp"

namespace seaforce::monitor {
namespace {

const std::string kSecret = "0123456789abcdef0123456789abcdef";

MonitorOptions options_for_test() {
  MonitorOptions o;
  o.address = "127.0.0.1:0";
  o.secret = kSecret;
  o.web_dir = std::filesystem::path(SEAFORCE_SOURCE_DIR) / "web";
  o.write_timeout = 0.5;
  return o;
}

struct Rig {
  rt::TelemetryPublisher telemetry{{.rate = 10000.0, .capacity = 4096}};
  std::atomic<int> stops{0};
  MonitorServer server;
  explicit Rig(const MonitorOptions& o = options_for_test())
      : server(o, telemetry,
               {[this] { ++stops; },
                [](const std::string& field, const std::string&) {
                  return GainChange{false, field + " = 99 is out of range [0, 50]", 0};
                },
                [] { return 1.5; }},
               MonitorMeta{"test", "ila", "sim", 3000.0, 200.0, 0.0, 2.0, {}}) {
    server.start();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(std::chrono::seconds(3));
    return c;
  }
};

void offer_records(rt::TelemetryPublisher& t, std::uint64_t from, std::uint64_t count) {
  for (std::uint64_t i = from; i < from + count; ++i) {
    rt::TraceRecord r;
    r.cycle = i;
    r.time = static_cast<double>(i) / 3000.0;
    r.tau_d = 0.001 * static_cast<double>(i);
    t.offer(r);
  }
}

TEST(MonitorServer, RefusesEveryRequestWithoutTheSecretAndDoesNothing) {
  Rig rig;
  auto c = rig.client();
  for (const std::string& path :
       std::vector<std::string>{"/", "/monitor.js", "/events", "/?secret=wrong" + kSecret}) {
    const auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 403) << path;
  }
  auto stop = c.Post("/stop", "", "application/json");
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 403);
  // The secret in the query or the cookie is not enough for a POST: only the header is.
  stop = c.Post(("/stop?secret=" + kSecret).c_str(), {{"Cookie", "seaforce_monitor=" + kSecret}},
                "", "application/json");
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 403);
  const auto gain =
      c.Post("/gain", R"({"field":"controller.switching_gain","value":"0.1"})", "application/json");
  ASSERT_TRUE(gain);
  EXPECT_EQ(gain->status, 403);
  EXPECT_EQ(rig.stops.load(), 0) << "a refused request did nothing";
  EXPECT_TRUE(rig.server.events().empty());

  const auto page = c.Get("/?secret=" + kSecret);
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("seaforce monitor"), std::string::npos);
  EXPECT_NE(page->get_header_value("Set-Cookie").find("HttpOnly; SameSite=Strict"),
            std::string::npos);
  const auto chart =
      c.Get("/vendor/uPlot.iife.min.js", {{"Cookie", "seaforce_monitor=" + kSecret}});
  ASSERT_TRUE(chart);
  EXPECT_EQ(chart->status, 200) << "the page's cookie serves its assets";
}

TEST(MonitorServer, HasNoEnableClearOrRearm) {
  Rig rig;
  auto c = rig.client();
  const httplib::Headers secret{{"X-Seaforce-Secret", kSecret}};
  for (const char* path : {"/enable", "/clear", "/arm", "/rearm"}) {
    const auto r = c.Post(path, secret, "", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 404) << path;
  }
}

TEST(MonitorServer, StopsWithTheSecretAndLogsIt) {
  Rig rig;
  auto c = rig.client();
  const auto r = c.Post("/stop", {{"X-Seaforce-Secret", kSecret}}, "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(rig.stops.load(), 1);
  const auto events = rig.server.events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "stop");
  EXPECT_EQ(events[0].text, "operator stop");
  EXPECT_EQ(events[0].run_time, 1.5);
}

TEST(MonitorServer, ARefusedGainComesBackWithItsReasonAndIsLogged) {
  Rig rig;
  std::atomic<bool> done{false};
  std::thread owner([&] {
    while (!done) {
      rig.server.serve_pending();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  auto c = rig.client();
  const auto r =
      c.Post("/gain", {{"X-Seaforce-Secret", kSecret}},
             R"({"field":"controller.switching_gain","value":"99"})", "application/json");
  done = true;
  owner.join();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  const auto body = nlohmann::json::parse(r->body);
  EXPECT_FALSE(body["applied"].get<bool>());
  EXPECT_NE(body["error"].get<std::string>().find("controller.switching_gain"), std::string::npos);
  const auto events = rig.server.events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "gain refused");
}

TEST(MonitorServer, RefusesANetworkAddressWithoutAllowRemote) {
  rt::TelemetryPublisher telemetry;
  MonitorOptions o = options_for_test();
  o.address = "0.0.0.0:0";
  try {
    MonitorServer server(o, telemetry, {}, {});
    FAIL() << "served a network address";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--monitor-allow-remote"), std::string::npos) << e.what();
  }
}

/// Opens an event stream and never reads from it.
int stalled_stream(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  int small = 4096;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  const std::string request =
      "GET /events?secret=" + kSecret + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  EXPECT_EQ(::send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  return fd;
}

TEST(MonitorServer, ViewersThatStopReadingHoldUpNeitherTheStreamNorStop) {
  MonitorOptions o = options_for_test();
  o.max_streams = 3;
  Rig rig(o);
  std::vector<int> stalled;
  for (int i = 0; i < 3; ++i) stalled.push_back(stalled_stream(rig.server.port()));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // 100000 records at 10 kHz of stream: about 50 MB of frames, far beyond the sockets' buffers.
  for (int chunk = 0; chunk < 20; ++chunk) {
    offer_records(rig.telemetry, 5000 * chunk, 5000);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (rig.server.frames() < rig.telemetry.frames() - rig.telemetry.dropped() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(rig.server.frames(), rig.telemetry.frames() - rig.telemetry.dropped())
      << "the hub took every frame while the viewers stalled";
  auto c = rig.client();
  const auto r = c.Post("/stop", {{"X-Seaforce-Secret", kSecret}}, "", "application/json");
  ASSERT_TRUE(r) << "Stop found a worker with every stream stalled";
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(rig.stops.load(), 1);
  const auto more = c.Get("/events?secret=" + kSecret);
  ASSERT_TRUE(more);
  EXPECT_EQ(more->status, 503) << "streams beyond max_streams are refused";
  for (const int fd : stalled) ::close(fd);
}

TEST(MonitorServer, StreamsTheMetaAndTheFrames) {
  Rig rig;
  offer_records(rig.telemetry, 0, 300);  // 100 ms of records: frames at 10 kHz of stream
  // The hub takes them on its own thread: wait until it has (a fixed sleep was too short under
  // the sanitizers).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (rig.server.frames() < rig.telemetry.frames() - rig.telemetry.dropped() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  rig.server.finish("test over");
  auto c = rig.client();
  std::string text;
  const auto r = c.Get("/events?secret=" + kSecret, [&](const char* data, std::size_t n) {
    text.append(data, n);
    return true;
  });
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(text.rfind("event: meta\n", 0), 0u) << text.substr(0, 200);
  EXPECT_NE(text.find("\"torque_limit\":2.0"), std::string::npos);
  EXPECT_NE(text.find("\"drive_fault\""), std::string::npos) << "the fault names from the enum";
  std::size_t frames = 0;
  for (std::size_t at = text.find("event: frame\n"); at != std::string::npos;
       at = text.find("event: frame\n", at + 1)) {
    ++frames;
  }
  EXPECT_EQ(frames, 300u);
  EXPECT_NE(text.find("event: end\n"), std::string::npos);
}

TEST(MonitorSecret, IsFreshAndLongAndAFileMustBeTheOwnersOnly) {
  EXPECT_EQ(make_monitor_secret().size(), 64u);
  EXPECT_NE(make_monitor_secret(), make_monitor_secret());
  const auto path = std::filesystem::temp_directory_path() / "seaforce_monitor_secret";
  std::ofstream(path) << kSecret << "\n";
  ::chmod(path.c_str(), 0644);
  EXPECT_THROW((void)read_monitor_secret(path, "--monitor-secret-file"), ConfigError);
  ::chmod(path.c_str(), 0600);
  EXPECT_EQ(read_monitor_secret(path, "--monitor-secret-file"), kSecret);
  std::filesystem::remove(path);
  EXPECT_TRUE(secret_matches(kSecret, kSecret));
  EXPECT_FALSE(secret_matches(kSecret.substr(1), kSecret));
  EXPECT_FALSE(secret_matches("", ""));
}

struct FakeRunner {
  rt::SupervisorState supervisor = rt::SupervisorState::kActive;
  rt::FaultSet faults;
  int published = 0;
  [[nodiscard]] rt::SupervisorState state() const { return supervisor; }
  [[nodiscard]] rt::FaultSet latched() const { return faults; }
  std::uint64_t set_controller_config(const ControllerConfig&) { return ++published; }
};

TEST(GainChange, GoesThroughTheScenarioValidationAndNamesTheField) {
  FakeRunner runner;
  Scenario live;
  const Scenario before = live;
  GainChange c = change_gain(runner, live, "controller.switching_gain", "-5");
  EXPECT_FALSE(c.applied);
  EXPECT_NE(c.error.find("controller.switching_gain"), std::string::npos) << c.error;
  EXPECT_EQ(runner.published, 0);
  EXPECT_EQ(to_yaml(live), to_yaml(before)) << "a refused change changes nothing";

  c = change_gain(runner, live, "plant.spring_stiffness", "2");
  EXPECT_FALSE(c.applied);
  EXPECT_NE(c.error.find("only controller.*"), std::string::npos) << c.error;

  c = change_gain(runner, live, "controller.no_such_gain", "2");
  EXPECT_FALSE(c.applied);
  EXPECT_NE(c.error.find("no_such_gain"), std::string::npos) << c.error;

  c = change_gain(runner, live, "controller.switching_gain", "0.3");
  EXPECT_TRUE(c.applied) << c.error;
  EXPECT_EQ(c.version, 1u);
  EXPECT_EQ(runner.published, 1);

  runner.supervisor = rt::SupervisorState::kFault;
  runner.faults.set(rt::SafetyFault::kDriveFault);
  c = change_gain(runner, live, "controller.switching_gain", "0.4");
  EXPECT_FALSE(c.applied);
  EXPECT_NE(c.error.find("tripped"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("drive_fault"), std::string::npos) << c.error;
  EXPECT_EQ(runner.published, 1);
}

}  // namespace
}  // namespace seaforce::monitor
