#pragma once
/// The operator's live view of a run: one page over HTTP (cpp-httplib), fed by Server-Sent
/// Events from the run's telemetry (rt/telemetry_publisher.hpp), with a Stop button and gain
/// changes. docs/monitor.md shows the page and its security model.
///
///   threads      hub: takes frames from the telemetry ring, keeps the last few seconds as JSON
///                and wakes the streams; HTTP workers: one per request or stream. None of them
///                can hold up the logging thread (a lossy ring) or the loop (which never sees
///                them). A viewer that stops reading only blocks its own worker, until the write
///                timeout closes its stream; at most max_streams streams are served at once so
///                that a worker is always free for Stop.
///   security     bound to loopback unless allow_remote; every request needs the secret: GET in
///                `?secret=` or in the cookie the page gets with it (HttpOnly, SameSite=Strict),
///                POST in the X-Seaforce-Secret header (no cookie: a cross-site form cannot send
///                it). Without it: 403, nothing done. There is no enable, clear or re-arm.
///   requests     POST /stop calls handlers.stop at once (any worker thread; it must be
///                thread-safe, as Runner::request_stop is). POST /gain is queued for the owner's
///                thread, which runs it in serve_pending() (the thread that also serves --watch
///                and --commands, so the live scenario has one writer).
///
///   MonitorServer monitor(options, telemetry, handlers);   // binds: ConfigError, runtime_error
///   monitor.start();  std::cout << monitor.url();
///   while (running) monitor.serve_pending();                // owner's thread, every few ms
///   monitor.finish("the run ended");  monitor.stop();

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "seaforce/monitor/gain_change.hpp"
#include "seaforce/monitor/telemetry_json.hpp"
#include "seaforce/rt/telemetry_publisher.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace seaforce::monitor {

struct MonitorOptions {
  std::string address = "127.0.0.1:0";  ///< HOST:PORT (numeric IPv4; port 0 = any free one)
  bool allow_remote = false;            ///< permit a HOST outside 127.0.0.0/8
  std::string secret;                   ///< required, at least 16 characters
  std::filesystem::path web_dir;        ///< the page and web/node_modules/uplot (npm ci)
  std::size_t history = 1000;           ///< frames a newly connected page receives [frames]
  int max_streams = 4;                  ///< event streams served at once
  double write_timeout = 2.0;           ///< a stream that cannot be written for this long ends [s]
  std::string option = "--monitor";     ///< the option named in messages
};

/// One operator action, as the report lists it.
struct OperatorEvent {
  double run_time = 0.0;  ///< run time when it happened [s]
  std::string wall_time;  ///< UTC, ISO 8601
  std::string kind;       ///< "stop", "gain", "gain refused"
  std::string text;       ///< what: the field and value, or the reason
};

struct MonitorHandlers {
  std::function<void()> stop;  ///< any thread, never blocks
  std::function<GainChange(const std::string& field, const std::string& value)> gain;  ///< owner
  std::function<double()> run_time;  ///< the run time now [s] (any thread)
};

class MonitorServer {
 public:
  MonitorServer(const MonitorOptions& options, rt::TelemetryPublisher& telemetry,
                MonitorHandlers handlers, MonitorMeta meta);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  void start();
  /// Tells the pages the run has ended (`summary`), lets the streams send it, stops serving.
  void finish(const std::string& summary);
  void stop();

  [[nodiscard]] int port() const noexcept { return port_; }
  /// http://HOST:PORT/?secret=... : what the operator opens.
  [[nodiscard]] std::string url() const;
  /// Owner's thread: runs the queued gain requests.
  void serve_pending();
  /// The gain table the page shows (after a change the owner sets the new values).
  void set_gains(std::vector<GainField> gains);
  [[nodiscard]] std::vector<OperatorEvent> events() const;
  /// Frames the hub has taken from the telemetry so far.
  [[nodiscard]] std::uint64_t frames() const noexcept { return sequence_.load(); }

 private:
  struct Message {
    std::uint64_t sequence;
    std::string text;  // a whole SSE message: "event: ...\ndata: ...\n\n"
  };
  struct GainRequest {
    std::string field;
    std::string value;
    std::promise<GainChange> reply;
  };

  void routes();
  bool authorised(const httplib::Request& request, bool post) const;
  void serve_events(httplib::Response& response);
  void serve_stop(httplib::Response& response);
  void serve_gain(const httplib::Request& request, httplib::Response& response);
  void hub() noexcept;
  void push_message(const std::string& event, const std::string& data);
  void record_event(const std::string& kind, const std::string& text);
  [[nodiscard]] std::string backlog(std::uint64_t after, std::uint64_t& last) const;

  MonitorOptions options_;
  rt::TelemetryPublisher& telemetry_;
  MonitorHandlers handlers_;
  std::unique_ptr<httplib::Server> server_;
  std::string host_;
  int port_ = 0;
  std::string page_, script_, style_, chart_script_, chart_style_;

  mutable std::mutex mutex_;  // guards everything below up to the threads
  std::condition_variable changed_;
  std::deque<Message> messages_;
  std::uint64_t next_message_ = 1;
  MonitorMeta meta_;
  std::vector<OperatorEvent> events_;
  std::deque<std::shared_ptr<GainRequest>> gain_requests_;
  bool finished_ = false;

  std::atomic<std::uint64_t> sequence_{0};
  std::atomic<int> streams_{0};
  std::atomic<bool> stopping_{false};
  std::thread listener_;
  std::thread hub_;
};

}  // namespace seaforce::monitor
