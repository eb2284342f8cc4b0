// Per-call cost of the drive protocol: CRC-32 of a packet, the keyed BLAKE2b tag, encoding and
// decoding (tag and checksum included) both packet types, rejecting a corrupted and a forged
// packet, and (for scale) one loopback UDP send + receive.
//
// Batches of kBatch calls are timed with CLOCK_MONOTONIC. Counters per call: mean_ns (CPU time /
// calls), p99_ns and worst_ns (99th percentile and maximum of the batch averages, wall clock).

#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <memory>

#include "seaforce/rt/crc32.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/latency_histogram.hpp"
#include "seaforce/rt/packet_authenticator.hpp"
#include "seaforce/rt/periodic_timer.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {
namespace {

constexpr int kBatch = 32;
constexpr std::uint32_t kSession = 12345;

const PacketAuthenticator& session_auth() {
  static const PacketAuthenticator auth = [] {
    initialize_crypto();
    return PacketAuthenticator(ProtocolKey::generate().bytes());
  }();
  return auth;
}

FeedbackPacket feedback(std::uint32_t sequence) {
  FeedbackPacket p;
  p.session = kSession;
  p.sequence = sequence;
  p.sample_sequence = sequence;
  p.status = kFeedbackEnabled;
  p.drive_time_ns = 333333ull * sequence;
  p.motor_counts = 1000 + sequence;
  p.link_counts = 990 + sequence;
  p.motor_velocity = 1.25f;
  p.link_velocity = -0.5f;
  p.applied_torque = 0.2f;
  p.command_ack = sequence - 1;
  return p;
}

template <class Body>
void timed(benchmark::State& state, Body&& body) {
  auto batches = std::make_unique<LatencyHistogram>();
  std::uint32_t n = 0;
  for (auto _ : state) {
    const std::int64_t begin = monotonic_now_ns();
    for (int k = 0; k < kBatch; ++k) body(++n);
    batches->record(monotonic_now_ns() - begin);
  }
  const double calls = static_cast<double>(state.iterations()) * kBatch;
  state.counters["mean_ns"] =
      benchmark::Counter(calls, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["p99_ns"] = static_cast<double>(batches->percentile(0.99)) / kBatch;
  state.counters["worst_ns"] = static_cast<double>(batches->max()) / kBatch;
  state.SetItemsProcessed(static_cast<std::int64_t>(calls));
}

void BM_Crc32FeedbackPacket(benchmark::State& state) {
  const FeedbackBytes bytes = encode(feedback(1), session_auth());
  timed(state, [&](std::uint32_t) {
    benchmark::DoNotOptimize(
        crc32(std::span<const std::uint8_t>(bytes.data(), kFeedbackPacketSize - 4)));
  });
}
BENCHMARK(BM_Crc32FeedbackPacket);

void BM_TagFeedbackPacket(benchmark::State& state) {
  const FeedbackBytes bytes = encode(feedback(1), session_auth());
  timed(state, [&](std::uint32_t) {
    benchmark::DoNotOptimize(session_auth().tag(
        std::span<const std::uint8_t>(bytes.data(), kFeedbackPacketSize - kTrailerSize)));
  });
}
BENCHMARK(BM_TagFeedbackPacket);

void BM_EncodeFeedback(benchmark::State& state) {
  timed(state,
        [](std::uint32_t n) { benchmark::DoNotOptimize(encode(feedback(n), session_auth())); });
}
BENCHMARK(BM_EncodeFeedback);

void BM_DecodeFeedback(benchmark::State& state) {
  const FeedbackBytes bytes = encode(feedback(7), session_auth());
  timed(state, [&](std::uint32_t) {
    FeedbackPacket p;
    benchmark::DoNotOptimize(decode(bytes, session_auth(), kSession, p));
    benchmark::DoNotOptimize(p);
  });
}
BENCHMARK(BM_DecodeFeedback);

void BM_DecodeCorruptedFeedback(benchmark::State& state) {
  FeedbackBytes bytes = encode(feedback(7), session_auth());
  bytes[30] ^= 0x04;  // fails at the checksum, before the tag
  timed(state, [&](std::uint32_t) {
    FeedbackPacket p;
    benchmark::DoNotOptimize(decode(bytes, session_auth(), kSession, p));
  });
}
BENCHMARK(BM_DecodeCorruptedFeedback);

void BM_DecodeForgedFeedback(benchmark::State& state) {
  FeedbackBytes bytes = encode(feedback(7), session_auth());
  bytes[30] ^= 0x04;
  reseal(bytes, PacketAuthenticator(ProtocolKey::generate().bytes()));  // fails at the tag
  timed(state, [&](std::uint32_t) {
    FeedbackPacket p;
    benchmark::DoNotOptimize(decode(bytes, session_auth(), kSession, p));
  });
}
BENCHMARK(BM_DecodeForgedFeedback);

void BM_EncodeDecodeCommand(benchmark::State& state) {
  timed(state, [](std::uint32_t n) {
    CommandPacket c;
    c.session = kSession;
    c.sequence = n;
    c.flags = kCommandEnable;
    c.setpoint = 0.25f;
    const CommandBytes bytes = encode(c, session_auth());
    CommandPacket d;
    benchmark::DoNotOptimize(decode(bytes, session_auth(), kSession, d));
    benchmark::DoNotOptimize(d);
  });
}
BENCHMARK(BM_EncodeDecodeCommand);

void BM_LoopbackUdpSendReceive(benchmark::State& state) {
  UdpSocket a({"127.0.0.1", 0});
  UdpSocket b({"127.0.0.1", 0});
  a.set_peer(UdpEndpoint{"127.0.0.1", b.local_port()});
  std::array<std::uint8_t, kMaxPacketSize + 1> buffer{};
  std::uint64_t missed = 0;
  timed(state, [&](std::uint32_t n) {
    const FeedbackBytes bytes = encode(feedback(n), session_auth());
    a.send(bytes);
    sockaddr_in from{};
    if (b.receive(buffer, from) < 0) ++missed;  // loopback delivers before sendto() returns
  });
  state.counters["not_yet_delivered"] = static_cast<double>(missed);
}
BENCHMARK(BM_LoopbackUdpSendReceive);

}  // namespace
}  // namespace seaforce::rt
