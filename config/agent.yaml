# Strider parameters, written from their schema: every key is required.
# strider-agent deployment: server, team, robot, start poses.
agent:
  # The SimSpark server (rcssserver3d or strider-sim).
  server:
    # Server host name or address (--host). (string, default "127.0.0.1")
    host: "127.0.0.1"
    # Agent port (--port). (integer in [1, 65535], default 3100)
    port: 3100
    # sync: every answer ends with (syn) and the server waits for it; realtime: the server steps every 20 ms (--sync / --realtime). (one of {sync, realtime}, default sync)
    mode: sync
    # Give up connecting after this. (real in [0.1, 120.0] s, default 5.0)
    connect_timeout_s: 5.0
    # A server silent this long ends the agent (--read-timeout-s). (real in [0.05, 600.0] s, default 10.0)
    read_timeout_s: 10.0
    # A server that does not take a message this long ends the agent. (real in [0.05, 600.0] s, default 5.0)
    write_timeout_s: 5.0
    # If several perceptions are waiting, answer only the newest. (boolean, default true)
    keep_newest: true
    # Sync mode: after the init the agent reads without answering until the server has been silent this long (50 perceptions at most), then answers the newest perception (the server's first cycles do not wait for answers: answered one by one, late, they leave every later action a cycle late). 0: answer every perception. (real in [0.0, 5.0] s, default 0.2)
    sync_catch_up_s: 0.2
  # Team name sent with init (--team). (string, default "Strider")
  team: "Strider"
  # Player number; 0 lets the server pick (--unum). (integer in [0, 11], default 0)
  unum: 0
  # NAO type 0-4 of a player whose number the server picks (unum 0). (integer in [0, 4], default 0)
  robot_type: 0
  # NAO type 0-4 of each player, by unum 1-11 (--type overrides): the server fields at most 7 robots of one type per team, at least 3 types in a team of 11 and no two types above 9 together (types 2 and 4 have type 0's legs). (list of 11 reals, each in [0.0, 4.0])
  robot_types: [0.0, 2.0, 2.0, 4.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  # Scene file the server builds the robot from. (string, default "rsg/agent/nao/nao_hetero.rsg")
  rsg: "rsg/agent/nao/nao_hetero.rsg"
  # Robot description (joint limits, speeds); relative to this file's folder. (string, default "robots/nao.yaml")
  robot_file: "robots/nao.yaml"
  # Beam poses in BeforeKickOff and after goals, one per unum 1-11.
  start:
    # Field x (towards the opponent goal), own half. (list of 11 reals, each in [-15.0, 0.0] m)
    x_m: [-14.0, -10.0, -10.0, -10.0, -6.0, -6.0, -6.0, -6.0, -2.5, -1.2, -0.45]
    # Field y (to the left). (list of 11 reals, each in [-10.0, 10.0] m)
    y_m: [0.0, -4.0, 0.0, 4.0, -6.0, -2.0, 2.0, 6.0, -3.0, 1.0, 0.0]
    # Heading, counter-clockwise from +x. (list of 11 reals, each in [-180.0, 180.0] deg)
    rot_deg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
