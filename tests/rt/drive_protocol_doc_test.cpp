// docs/drive_protocol.md against the bytes the encoder writes: every documented field of every
// type, read at its documented offset with its documented type from an encoded datagram, holds
// the value that was encoded; the documented fields tile the datagram; the tag and the CRC sit
// where the document says and cover what it says. The doc is read as committed, so a drive
// written from it talks to seaforce.

#include <gtest/gtest.h>

#include <bit>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "protocol_test_support.hpp"
#include "seaforce/rt/crc32.hpp"
#include "seaforce/rt/drive_protocol.hpp"

namespace seaforce::rt {
namespace {

struct DocRow {
  std::size_t offset = 0;
  std::string type;  // "u16", "f32", "u8[16]"
  std::string field;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" `");
  const auto e = s.find_last_not_of(" `");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

/// The rows of every "## Section" table of the document, by section title.
std::map<std::string, std::vector<DocRow>> read_doc_tables() {
  std::ifstream in(std::filesystem::path(SEAFORCE_SOURCE_DIR) / "docs" / "drive_protocol.md");
  std::map<std::string, std::vector<DocRow>> tables;
  std::string line;
  std::string section;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    if (section.empty() || line.rfind("| ", 0) != 0 || line.rfind("| offset", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(trim(cell));
    if (cells.size() < 3) continue;
    tables[section].push_back({std::stoul(cells[0]), cells[1], cells[2]});
  }
  return tables;
}

std::size_t type_size(const std::string& type) {
  if (type == "u8") return 1;
  if (type == "u16") return 2;
  if (type == "u32" || type == "f32") return 4;
  if (type == "u64") return 8;
  if (type.rfind("u8[", 0) == 0) return std::stoul(type.substr(3));
  ADD_FAILURE() << "unknown type " << type;
  return 0;
}

std::uint64_t read_le(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t size) {
  std::uint64_t v = 0;
  for (std::size_t i = size; i-- > 0;) v = (v << 8) | bytes[at + i];
  return v;
}

/// What an encoded field holds: a number (integers and the bits of a float), or bytes.
struct Expected {
  std::uint64_t number = 0;
  std::vector<std::uint8_t> bytes;
};

void check_against_doc(const std::string& section, std::span<const std::uint8_t> datagram,
                       const std::map<std::string, Expected>& expected,
                       const PacketAuthenticator& auth) {
  const auto tables = read_doc_tables();
  ASSERT_TRUE(tables.count("Header") && tables.count(section)) << section;
  std::vector<DocRow> rows = tables.at("Header");
  rows.insert(rows.end(), tables.at(section).begin(), tables.at(section).end());
  std::size_t next = 0;
  for (const DocRow& row : rows) {
    SCOPED_TRACE(section + "." + row.field);
    const std::size_t size = type_size(row.type);
    EXPECT_EQ(row.offset, next) << "the documented fields leave a gap or overlap";
    next = row.offset + size;
    ASSERT_LE(next, datagram.size());
    if (row.field == "tag") {
      EXPECT_TRUE(
          auth.verify(datagram.first(row.offset), datagram.subspan(row.offset).first<kTagSize>()));
    } else if (row.field == "crc32") {
      EXPECT_EQ(read_le(datagram, row.offset, 4), crc32(datagram.first(row.offset)));
    } else if (row.field.rfind("reserved", 0) == 0) {
      for (std::size_t i = 0; i < size; ++i) EXPECT_EQ(datagram[row.offset + i], 0);
    } else if (!expected.count(row.field)) {
      ADD_FAILURE() << "a documented field the test does not know";
    } else if (row.type.rfind("u8[", 0) == 0) {
      const std::vector<std::uint8_t> got(datagram.begin() + static_cast<long>(row.offset),
                                          datagram.begin() + static_cast<long>(next));
      EXPECT_EQ(got, expected.at(row.field).bytes);
    } else {
      EXPECT_EQ(read_le(datagram, row.offset, size), expected.at(row.field).number);
    }
  }
  EXPECT_EQ(next, datagram.size()) << "the documented fields do not end at the datagram's end";
}

std::uint64_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

std::map<std::string, Expected> header(PacketType type, std::size_t size, std::uint16_t flags,
                                       std::uint32_t session, std::uint32_t sequence) {
  return {{"magic", {0x4653}},
          {"version", {kProtocolVersion}},
          {"type", {static_cast<std::uint64_t>(type)}},
          {"size", {size}},
          {"flags", {flags}},
          {"session", {session}},
          {"sequence", {sequence}}};
}

Nonce nonce(std::uint8_t first) {
  Nonce n{};
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = static_cast<std::uint8_t>(first + 3 * i);
  return n;
}

class DriveProtocolDoc : public ::testing::Test {
 protected:
  void SetUp() override { initialize_crypto(); }
  const ProtocolKey key_ = testing::fixed_key(7);
  const PacketAuthenticator auth_{key_.bytes()};
};

TEST_F(DriveProtocolDoc, CommandBytesAreWhereTheDocSays) {
  CommandPacket c;
  c.session = 0xA1B2C3D4u;
  c.sequence = 0x01020304u;
  c.flags = kCommandEnable | kCommandClose;
  c.host_time_ns = 0x1122334455667788ull;
  c.setpoint = -1.25f;
  c.mode = CommandMode::kCurrent;
  c.feedback_ack = 0x0A0B0C0Du;
  auto expected = header(PacketType::kCommand, kCommandPacketSize, c.flags, c.session, c.sequence);
  expected["host_time_ns"] = {c.host_time_ns};
  expected["setpoint"] = {bits(c.setpoint)};
  expected["mode"] = {2};
  expected["feedback_ack"] = {c.feedback_ack};
  check_against_doc("Command", encode(c, auth_), expected, auth_);
}

TEST_F(DriveProtocolDoc, FeedbackBytesAreWhereTheDocSays) {
  FeedbackPacket f;
  f.session = 0xA1B2C3D4u;
  f.sequence = 0x05060708u;
  f.status = kFeedbackEnabled | kFeedbackAckLag;
  f.drive_time_ns = 0x0123456789ABCDEFull;
  f.sample_sequence = 0x00010203u;
  f.motor_counts = 0xDEADBEEFu;
  f.link_counts = 0xCAFEF00Du;
  f.motor_velocity = -12.5f;
  f.link_velocity = 3.25f;
  f.applied_torque = 0.75f;
  f.command_ack = 0x11121314u;
  auto expected =
      header(PacketType::kFeedback, kFeedbackPacketSize, f.status, f.session, f.sequence);
  expected["drive_time_ns"] = {f.drive_time_ns};
  expected["sample_sequence"] = {f.sample_sequence};
  expected["motor_counts"] = {f.motor_counts};
  expected["link_counts"] = {f.link_counts};
  expected["motor_velocity"] = {bits(f.motor_velocity)};
  expected["link_velocity"] = {bits(f.link_velocity)};
  expected["applied_torque"] = {bits(f.applied_torque)};
  expected["command_ack"] = {f.command_ack};
  check_against_doc("Feedback", encode(f, auth_), expected, auth_);
}

TEST_F(DriveProtocolDoc, HelloBytesAreWhereTheDocSays) {
  HelloPacket h;
  h.client_nonce = nonce(1);
  h.challenge = nonce(3);
  auto expected = header(PacketType::kHello, kHelloPacketSize, 0, 0, 0);
  expected["client_nonce"] = {0, {h.client_nonce.begin(), h.client_nonce.end()}};
  expected["challenge"] = {0, {h.challenge.begin(), h.challenge.end()}};
  check_against_doc("Hello", encode(h, auth_), expected, auth_);
}

TEST_F(DriveProtocolDoc, ChallengeBytesAreWhereTheDocSays) {
  ChallengePacket c;
  c.client_nonce = nonce(11);
  c.challenge = nonce(13);
  auto expected = header(PacketType::kChallenge, kChallengePacketSize, 0, 0, 0);
  expected["client_nonce"] = {0, {c.client_nonce.begin(), c.client_nonce.end()}};
  expected["challenge"] = {0, {c.challenge.begin(), c.challenge.end()}};
  check_against_doc("Challenge", encode(c, auth_), expected, auth_);
}

TEST_F(DriveProtocolDoc, AcceptBytesAreWhereTheDocSays) {
  AcceptPacket a;
  a.session = 0x31323334u;
  a.client_nonce = nonce(5);
  a.drive_nonce = nonce(9);
  auto expected = header(PacketType::kAccept, kAcceptPacketSize, 0, a.session, 0);
  expected["client_nonce"] = {0, {a.client_nonce.begin(), a.client_nonce.end()}};
  expected["drive_nonce"] = {0, {a.drive_nonce.begin(), a.drive_nonce.end()}};
  check_against_doc("Accept", encode(a, auth_), expected, auth_);
}

}  // namespace
}  // namespace seaforce::rt
