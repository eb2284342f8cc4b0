#include "seaforce/monitor/monitor_server.hpp"

#include <arpa/inet.h>
#include <httplib.h>

#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "seaforce/core/config_error.hpp"
#include "seaforce/monitor/monitor_secret.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::monitor {
namespace {

constexpr const char* kSecretHeader = "X-Seaforce-Secret";
constexpr const char* kCookie = "seaforce_monitor";

std::string read_asset(const std::filesystem::path& path, const std::string& option) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(option + ": the page's file " + path.string() +
                      " is missing (the page and its charting library come from web/: run "
                      "`npm ci` there, as scripts/install-deps.sh does)");
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string cookie_value(const std::string& header) {
  const std::string key = std::string(kCookie) + "=";
  for (std::size_t at = header.find(key); at != std::string::npos; at = header.find(key, at + 1)) {
    if (at == 0 || header[at - 1] == ' ' || header[at - 1] == ';') {
      const std::size_t begin = at + key.size();
      return header.substr(begin, header.find(';', begin) - begin);
    }
  }
  return {};
}

void reply_json(httplib::Response& response, int status, const nlohmann::json& body) {
  response.status = status;
  response.set_content(body.dump(), "application/json");
}

/// The HOST of HOST:PORT, refused outside loopback unless allowed (ConfigError naming option).
rt::UdpEndpoint checked_address(const MonitorOptions& o) {
  const rt::UdpEndpoint endpoint = rt::parse_endpoint(o.address, o.option);
  const sockaddr_in address = rt::resolve_endpoint(endpoint, /*allow_non_loopback=*/true, o.option);
  if (!rt::is_loopback(address) && !o.allow_remote) {
    throw ConfigError(o.option + " = '" + o.address +
                      "': not a loopback address; the page can stop the run and change its "
                      "gains, so serving it to a network needs --monitor-allow-remote (allowed "
                      "without it: 127.0.0.0/8)");
  }
  if (o.secret.size() < 16) throw ConfigError(o.option + ": the session secret is too short");
  return endpoint;
}

}  // namespace

MonitorServer::MonitorServer(const MonitorOptions& options, rt::TelemetryPublisher& telemetry,
                             MonitorHandlers handlers, MonitorMeta meta)
    : options_(options),
      telemetry_(telemetry),
      handlers_(std::move(handlers)),
      server_(std::make_unique<httplib::Server>()),
      meta_(std::move(meta)) {
  const rt::UdpEndpoint endpoint = checked_address(options_);
  const std::filesystem::path web = options_.web_dir;
  const std::filesystem::path uplot = web / "node_modules" / "uplot" / "dist";
  page_ = read_asset(web / "index.html", options_.option);
  script_ = read_asset(web / "monitor.js", options_.option);
  style_ = read_asset(web / "monitor.css", options_.option);
  chart_script_ = read_asset(uplot / "uPlot.iife.min.js", options_.option);
  chart_style_ = read_asset(uplot / "uPlot.min.css", options_.option);

  // A worker per stream and per request, a few more than the streams allowed, so that Stop
  // always finds one; one request per connection, so that an idle page holds no worker.
  const int workers = options_.max_streams + 4;
  server_->new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  server_->set_keep_alive_max_count(1);
  const auto timeout = std::chrono::duration<double>(options_.write_timeout);
  server_->set_write_timeout(std::chrono::duration_cast<std::chrono::microseconds>(timeout));
  server_->set_read_timeout(std::chrono::seconds(2));
  routes();
  host_ = endpoint.host;
  if (endpoint.port == 0) {
    port_ = server_->bind_to_any_port(host_);
  } else {
    port_ = server_->bind_to_port(host_, endpoint.port) ? endpoint.port : -1;
  }
  if (port_ <= 0) {
    throw std::runtime_error(options_.option + " = '" + options_.address +
                             "': cannot listen there (is the port taken?)");
  }
}

MonitorServer::~MonitorServer() { stop(); }

void MonitorServer::start() {
  hub_ = std::thread([this] { hub(); });
  listener_ = std::thread([this] { server_->listen_after_bind(); });
}

void MonitorServer::stop() {
  if (stopping_.exchange(true)) return;
  changed_.notify_all();
  server_->stop();
  if (listener_.joinable()) listener_.join();
  if (hub_.joinable()) hub_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& request : gain_requests_) {
    request->reply.set_value({false, "the run has ended", 0});
  }
  gain_requests_.clear();
}

std::string MonitorServer::url() const {
  return "http://" + host_ + ":" + std::to_string(port_) + "/?secret=" + options_.secret;
}

bool MonitorServer::authorised(const httplib::Request& request, bool post) const {
  if (post) return secret_matches(request.get_header_value(kSecretHeader), options_.secret);
  return secret_matches(request.get_param_value("secret"), options_.secret) ||
         secret_matches(cookie_value(request.get_header_value("Cookie")), options_.secret);
}

void MonitorServer::routes() {
  server_->set_pre_routing_handler(
      [this](const httplib::Request& request, httplib::Response& response) {
        if (authorised(request, request.method != "GET"))
          return httplib::Server::HandlerResponse::Unhandled;
        response.status = 403;
        response.set_content(
            "403: this monitor needs its session secret (the URL printed by "
            "`seaforce run`)\n",
            "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      });
  auto asset = [this](const std::string& path, const std::string& text, const char* type) {
    server_->Get(path, [this, &text, type](const httplib::Request&, httplib::Response& response) {
      response.set_header("Cache-Control", "no-store");
      response.set_header("Set-Cookie", std::string(kCookie) + "=" + options_.secret +
                                            "; HttpOnly; SameSite=Strict; Path=/");
      response.set_content(text, type);
    });
  };
  asset("/", page_, "text/html; charset=utf-8");
  asset("/monitor.js", script_, "text/javascript");
  asset("/monitor.css", style_, "text/css");
  asset("/vendor/uPlot.iife.min.js", chart_script_, "text/javascript");
  asset("/vendor/uPlot.min.css", chart_style_, "text/css");
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& response) {
    serve_events(response);
  });
  server_->Post("/stop", [this](const httplib::Request&, httplib::Response& response) {
    serve_stop(response);
  });
  server_->Post("/gain", [this](const httplib::Request& request, httplib::Response& response) {
    serve_gain(request, response);
  });
}

void MonitorServer::serve_stop(httplib::Response& response) {
  // First the stop, then the bookkeeping: nothing stands between the request and the loop.
  handlers_.stop();
  record_event("stop", "operator stop");
  reply_json(response, 200, {{"stopped", true}, {"reason", "operator stop"}});
}

void MonitorServer::serve_gain(const httplib::Request& request, httplib::Response& response) {
  nlohmann::json body = nlohmann::json::parse(request.body, nullptr, /*allow_exceptions=*/false);
  if (!body.is_object() || !body.contains("field") || !body["field"].is_string() ||
      !body.contains("value") || !body["value"].is_string()) {
    reply_json(
        response, 400,
        {{"applied", false},
         {"error", "a gain change is {\"field\": \"controller.NAME\", \"value\": \"TEXT\"}"}});
    return;
  }
  auto pending = std::make_shared<GainRequest>();
  pending->field = body["field"].get<std::string>();
  pending->value = body["value"].get<std::string>();
  std::future<GainChange> reply = pending->reply.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_ || stopping_) {
      reply_json(response, 409, {{"applied", false}, {"error", "the run has ended"}});
      return;
    }
    gain_requests_.push_back(pending);
  }
  if (reply.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    reply_json(response, 503, {{"applied", false}, {"error", "the run did not answer in 5 s"}});
    return;
  }
  const GainChange change = reply.get();
  const std::string what = pending->field + " = " + pending->value;
  record_event(change.applied ? "gain" : "gain refused",
               change.applied ? what + " (parameter version " + std::to_string(change.version) + ")"
                              : change.error);
  nlohmann::json gains = nlohmann::json::array();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const GainField& g : meta_.gains) {
      gains.push_back({{"path", g.path}, {"value", g.value}, {"unit", g.unit}});
    }
  }
  reply_json(response, change.applied ? 200 : 422,
             {{"applied", change.applied},
              {"error", change.error},
              {"field", pending->field},
              {"version", change.version},
              {"gains", gains}});
}

void MonitorServer::serve_pending() {
  std::deque<std::shared_ptr<GainRequest>> requests;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requests.swap(gain_requests_);
  }
  for (const auto& request : requests) {
    try {
      request->reply.set_value(handlers_.gain(request->field, request->value));
    } catch (const std::exception& e) {
      request->reply.set_value({false, e.what(), 0});
    }
  }
}

void MonitorServer::set_gains(std::vector<GainField> gains) {
  std::lock_guard<std::mutex> lock(mutex_);
  meta_.gains = std::move(gains);
}

std::vector<OperatorEvent> MonitorServer::events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return events_;
}

void MonitorServer::record_event(const std::string& kind, const std::string& text) {
  OperatorEvent event{handlers_.run_time ? handlers_.run_time() : 0.0, utc_now(), kind, text};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(event);
  }
  push_message("operator", nlohmann::json{{"run_time", event.run_time},
                                          {"wall_time", event.wall_time},
                                          {"kind", event.kind},
                                          {"text", event.text}}
                               .dump());
}

void MonitorServer::push_message(const std::string& event, const std::string& data) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back({next_message_++, "event: " + event + "\ndata: " + data + "\n\n"});
    while (messages_.size() > options_.history) messages_.pop_front();
  }
  changed_.notify_all();
}

void MonitorServer::finish(const std::string& summary) {
  push_message("end", nlohmann::json{{"summary", summary}}.dump());
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
}

void MonitorServer::hub() noexcept {
  try {
    while (!stopping_) {
      bool any = false;
      while (auto frame = telemetry_.try_pop()) {
        any = true;
        push_message("frame", frame_json(*frame, sequence_.fetch_add(1) + 1));
      }
      if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  } catch (...) {
    // Out of memory for a message: the view stops updating; the run is not concerned.
  }
}

std::string MonitorServer::backlog(std::uint64_t after, std::uint64_t& last) const {
  std::string text;
  for (const Message& m : messages_) {
    if (m.sequence <= after) continue;
    text += m.text;
    last = m.sequence;
  }
  return text;
}

void MonitorServer::serve_events(httplib::Response& response) {
  if (streams_.fetch_add(1) >= options_.max_streams) {
    streams_.fetch_sub(1);
    response.status = 503;
    response.set_content(
        "503: " + std::to_string(options_.max_streams) + " pages are watching already\n",
        "text/plain");
    return;
  }
  response.set_header("Cache-Control", "no-store");
  auto last = std::make_shared<std::uint64_t>(0);
  auto meta_sent = std::make_shared<bool>(false);
  response.set_chunked_content_provider(
      "text/event-stream",
      [this, last, meta_sent](std::size_t, httplib::DataSink& sink) {
        std::string text;
        bool ended = false;
        {
          std::unique_lock<std::mutex> lock(mutex_);
          if (!*meta_sent) {
            text = "event: meta\ndata: " + meta_json(meta_) + "\n\n";
            *meta_sent = true;
          }
          changed_.wait_for(lock, std::chrono::milliseconds(250), [&] {
            return stopping_ || (!messages_.empty() && messages_.back().sequence > *last);
          });
          text += backlog(*last, *last);
          ended = finished_ || stopping_;
        }
        if (text.empty()) text = ": idle\n\n";  // finds a closed page
        if (!sink.write(text.data(), text.size())) return false;
        if (ended) sink.done();
        return true;
      },
      [this](bool) { streams_.fetch_sub(1); });
}

}  // namespace seaforce::monitor
