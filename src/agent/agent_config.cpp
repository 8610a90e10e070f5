#include "strider/agent/agent_config.hpp"

namespace strider::agent {

void declare_params(params::Block& root, AgentConfig& c) {
  params::Block agent = root.block("agent", "strider-agent deployment: server, team, robot, start poses.");

  params::Block server = agent.block("server", "The SimSpark server (rcssserver3d or strider-sim).");
  server.text("host", c.server.host, {.def = "127.0.0.1", .doc = "Server host name or address (--host)."});
  server.integer("port", c.server.port, {.def = 3100, .min = 1, .max = 65535, .doc = "Agent port (--port)."});
  server.choice("mode", c.server.mode, {{"sync", SyncMode::Sync}, {"realtime", SyncMode::Realtime}}, SyncMode::Sync,
                "sync: every answer ends with (syn) and the server waits for it; realtime: the server steps "
                "every 20 ms (--sync / --realtime).");
  server.real("connect_timeout_s", c.server.connect_timeout_s,
              {.unit = params::kSeconds, .def = 5.0, .min = 0.1, .max = 120.0, .doc = "Give up connecting after this."});
  server.real("read_timeout_s", c.server.read_timeout_s,
              {.unit = params::kSeconds, .def = 10.0, .min = 0.05, .max = 600.0,
               .doc = "A server silent this long ends the agent (--read-timeout-s)."});
  server.real("write_timeout_s", c.server.write_timeout_s,
              {.unit = params::kSeconds, .def = 5.0, .min = 0.05, .max = 600.0,
               .doc = "A server that does not take a message this long ends the agent."});
  server.boolean("keep_newest", c.server.keep_newest,
                 {.def = true, .doc = "If several perceptions are waiting, answer only the newest."});
  server.real("sync_catch_up_s", c.server.sync_catch_up_s,
              {.unit = params::kSeconds, .def = 0.2, .min = 0.0, .max = 5.0,
               .doc = "Sync mode: after the init the agent reads without answering until the server has been "
                      "silent this long (50 perceptions at most), then answers the newest perception (the "
                      "server steps a new robot's first cycles without waiting: answered one by one, late, they leave "
                      "every later action a cycle late). 0: answer every perception."});

  agent.text("team", c.team, {.def = "Strider", .doc = "Team name sent with init (--team)."});
  agent.integer("unum", c.unum, {.def = 0, .min = 0, .max = 11, .doc = "Player number; 0 lets the server pick (--unum)."});
  agent.integer("robot_type", c.robot_type,
                {.def = 0, .min = 0, .max = 4, .doc = "NAO type 0-4 of a player whose number the server picks (unum 0)."});
  agent.reals("robot_types", c.robot_types,
              {.def = {0, 2, 2, 4, 4, 0, 0, 0, 0, 0, 0}, .min = 0.0, .max = 4.0,
               .doc = "NAO type 0-4 of each player, by unum 1-11 (--type overrides): the server fields at most 7 "
                      "robots of one type per team, at least 3 types in a team of 11 and no two types above 9 "
                      "together (types 2 and 4 have type 0's legs)."});
  agent.text("rsg", c.rsg, {.def = "rsg/agent/nao/nao_hetero.rsg", .doc = "Scene file the server builds the robot from."});
  agent.text("robot_file", c.robot_file,
             {.def = "robots/nao.yaml", .doc = "Robot description (joint limits, speeds); relative to this file's folder."});

  params::Block start = agent.block("start", "Beam poses in BeforeKickOff and after goals, one per unum 1-11.");
  start.reals("x_m", c.start.x_m,
              {.unit = params::kMeters, .def = {-14.0, -10.0, -10.0, -10.0, -6.0, -6.0, -6.0, -6.0, -2.5, -1.2, -0.45},
               .min = -15.0, .max = 0.0, .doc = "Field x (towards the opponent goal), own half."});
  start.reals("y_m", c.start.y_m,
              {.unit = params::kMeters, .def = {0.0, -4.0, 0.0, 4.0, -6.0, -2.0, 2.0, 6.0, -3.0, 1.0, 0.0},
               .min = -10.0, .max = 10.0, .doc = "Field y (to the left)."});
  start.reals("rot_deg", c.start.rot_rad,
              {.unit = params::kDegrees, .def = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, .min = -180.0, .max = 180.0,
               .doc = "Heading, counter-clockwise from +x."});
}

}  // namespace strider::agent
