// strider-dump: decodes raw SimSpark perception messages, one per line (a file or stdin), and
// prints each as one JSON line in SI units (Strider's robot frame), then a summary line
// "read N, decoded N, failed N". Exit status 1 if any line failed to decode.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include "strider/protocol/perception_decoder.hpp"

namespace {

using namespace strider;
using namespace strider::protocol;

class Json {
 public:
  void raw(std::string_view s) { out_ += s; }
  void key(std::string_view k) {
    string(k);
    out_ += ':';
    fresh_ = true;
  }
  void number(double v) {
    comma();
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out_ += buf;
  }
  void integer(long long v) {
    comma();
    out_ += std::to_string(v);
  }
  void boolean(bool b) {
    comma();
    out_ += b ? "true" : "false";
  }
  void null() {
    comma();
    out_ += "null";
  }
  void string(std::string_view s) {
    comma();
    out_ += '"';
    for (char c : s) {
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        out_ += buf;
      } else {
        out_ += c;
      }
    }
    out_ += '"';
  }
  void vec(const Eigen::Vector3d& v) {
    open('[');
    number(v.x());
    number(v.y());
    number(v.z());
    close(']');
  }
  void polar(const Polar& p) {
    open('[');
    number(p.distance_m);
    number(p.horizontal_rad);
    number(p.vertical_rad);
    close(']');
  }
  void open(char c) {
    comma();
    out_ += c;
    fresh_ = true;
  }
  void close(char c) {
    out_ += c;
    fresh_ = false;
  }
  const std::string& str() const { return out_; }
  void clear() {
    out_.clear();
    fresh_ = true;
  }

 private:
  void comma() {
    if (!fresh_) out_ += ',';
    fresh_ = false;
  }
  std::string out_;
  bool fresh_ = true;
};

void to_json(const Perception& p, Json& j) {
  j.open('{');
  j.key("sim_time_s");
  if (p.has_time) j.number(p.sim_time_s); else j.null();
  j.key("game");
  if (p.has_game_state) {
    j.open('{');
    j.key("game_time_s");
    j.number(p.game.game_time_s);
    j.key("play_mode");
    j.string(play_mode_name(p.game.play_mode));
    j.key("score_left");
    j.integer(p.game.score_left);
    j.key("score_right");
    j.integer(p.game.score_right);
    if (p.game.unum) {
      j.key("unum");
      j.integer(*p.game.unum);
    }
    if (p.game.team_side) {
      j.key("team_side");
      j.string(*p.game.team_side == TeamSide::Left ? "left" : "right");
    }
    j.close('}');
  } else {
    j.null();
  }
  j.key("gyro_rad_s");
  if (p.has_gyro) j.vec(p.gyro_rad_s); else j.null();
  j.key("accel_m_s2");
  if (p.has_accel) j.vec(p.accel_m_s2); else j.null();
  j.key("joint_angle_rad");
  j.open('{');
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!p.joint_present[i]) continue;
    j.key(kJointNames[i].perceptor);
    j.number(p.joint_angle_rad[i]);
  }
  j.close('}');
  j.key("foot_contacts");
  j.open('{');
  for (std::size_t i = 0; i < kFootSensorCount; ++i) {
    if (!p.foot[i].contact) continue;
    j.key(kFootSensorNames[i]);
    j.open('{');
    j.key("foot_p_contact_m");
    j.vec(p.foot[i].foot_p_contact_m);
    j.key("force_n");
    j.vec(p.foot[i].force_n);
    j.close('}');
  }
  j.close('}');
  j.key("vision");
  if (p.vision.present) {
    const Vision& v = p.vision;
    j.open('{');
    j.key("landmarks");
    j.open('{');
    for (std::size_t i = 0; i < kLandmarkCount; ++i) {
      if (!v.landmark_seen[i]) continue;
      j.key(kLandmarkNames[i]);
      j.polar(v.landmark[i]);
    }
    j.close('}');
    j.key("ball");
    if (v.ball_seen) j.polar(v.ball); else j.null();
    j.key("players");
    j.open('[');
    for (std::size_t i = 0; i < v.player_count; ++i) {
      const SeenPlayer& pl = v.players[i];
      j.open('{');
      j.key("team");
      j.string(pl.team.view());
      j.key("id");
      if (pl.id) j.integer(*pl.id); else j.null();
      for (std::size_t b = 0; b < kBodyPartCount; ++b) {
        if (!pl.part_seen[b]) continue;
        j.key(kBodyPartNames[b]);
        j.polar(pl.part[b]);
      }
      j.close('}');
    }
    j.close(']');
    j.key("lines");
    j.open('[');
    for (std::size_t i = 0; i < v.line_count; ++i) {
      j.open('[');
      j.polar(v.lines[i].begin);
      j.polar(v.lines[i].end);
      j.close(']');
    }
    j.close(']');
    j.key("overflow");
    j.integer(v.overflow_count);
    j.close('}');
  } else {
    j.null();
  }
  j.key("hear");
  j.open('[');
  for (std::size_t i = 0; i < p.heard_count; ++i) {
    const HeardMessage& h = p.heard[i];
    j.open('{');
    j.key("team");
    j.string(h.team.view());
    j.key("game_time_s");
    j.number(h.game_time_s);
    j.key("direction_rad");
    if (h.direction_rad) j.number(*h.direction_rad); else j.string("self");
    j.key("message");
    j.string(h.message.view());
    j.close('}');
  }
  j.close(']');
  if (p.world_p_torso_m) {
    j.key("world_p_torso_m");
    j.vec(*p.world_p_torso_m);
  }
  if (p.world_yaw_rad) {
    j.key("world_yaw_rad");
    j.number(*p.world_yaw_rad);
  }
  j.key("counters");
  j.open('{');
  j.key("unknown_perceptors");
  j.integer(p.counters.unknown_perceptors);
  j.key("unknown_joints");
  j.integer(p.counters.unknown_joints);
  j.key("unknown_names");
  j.integer(p.counters.unknown_names);
  j.key("truncated_texts");
  j.integer(p.counters.truncated_texts);
  j.key("dropped");
  j.integer(p.counters.dropped);
  j.close('}');
  j.close('}');
}

int usage(std::FILE* to, int status) {
  std::fprintf(to,
               "usage: strider-dump [FILE|-]\n"
               "Decodes SimSpark perception messages, one per line (FILE, or stdin for - or no argument),\n"
               "prints one JSON line per message (SI units, robot frame x forward, y left, z up) and\n"
               "then 'read N, decoded N, failed N'. Exit status 1 if any line failed.\n");
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  std::istream* in = &std::cin;
  std::ifstream file;
  if (argc > 2) return usage(stderr, 2);
  if (argc == 2) {
    const std::string_view arg = argv[1];
    if (arg == "-h" || arg == "--help") return usage(stdout, 0);
    if (arg != "-") {
      file.open(argv[1]);
      if (!file) {
        std::fprintf(stderr, "strider-dump: cannot open '%s'\n", argv[1]);
        return 2;
      }
      in = &file;
    }
  }
  PerceptionDecoder decoder;
  Perception p;
  Json json;
  std::size_t read = 0, decoded = 0, failed = 0;
  for (std::string line; std::getline(*in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++read;
    const auto err = decoder.decode(line, p);
    if (err) {
      ++failed;
      std::fprintf(stderr, "line %zu: %.*s at byte %zu\n", read, static_cast<int>(err.message.size()),
                   err.message.data(), err.offset);
      continue;
    }
    ++decoded;
    json.clear();
    to_json(p, json);
    std::fwrite(json.str().data(), 1, json.str().size(), stdout);
    std::fputc('\n', stdout);
  }
  std::printf("read %zu, decoded %zu, failed %zu\n", read, decoded, failed);
  return failed == 0 ? 0 : 1;
}
