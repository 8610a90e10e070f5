// The steering datagram parser and the inbox's latest-wins rule.
#include <gtest/gtest.h>

#include <string>

#include "strider/walk/steering.hpp"

namespace strider::walk {
namespace {

TEST(SteeringParser, WellFormedMessages) {
  SteeringParse p = parse_steering_datagram("walk 0.5 -0.25 0.3");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.message.verb, SteeringVerb::Walk);
  EXPECT_EQ(p.message.vx_fraction, 0.5);
  EXPECT_EQ(p.message.vy_fraction, -0.25);
  EXPECT_EQ(p.message.turn_rate_rad_s, 0.3);
  EXPECT_FALSE(p.message.game_time_s.has_value());

  p = parse_steering_datagram("walk\t+1  -1 -2.5e-1 12.34\r\n");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.message.vx_fraction, 1.0);
  EXPECT_EQ(p.message.vy_fraction, -1.0);
  EXPECT_EQ(p.message.turn_rate_rad_s, -0.25);
  EXPECT_EQ(p.message.game_time_s, 12.34);

  p = parse_steering_datagram("stop\n");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.message.verb, SteeringVerb::Stop);
  p = parse_steering_datagram("stop 3");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.message.game_time_s, 3.0);
}

TEST(SteeringParser, MalformedMessagesGiveTheirError) {
  const std::pair<std::string, SteeringError> cases[] = {
      {"", SteeringError::Empty},
      {" \t\r\n", SteeringError::Empty},
      {"run 1 0 0", SteeringError::UnknownVerb},
      {"WALK 1 0 0", SteeringError::UnknownVerb},
      {"walk", SteeringError::MissingField},
      {"walk 0.1 0.2", SteeringError::MissingField},
      {"walk 0.1 0.2 0.3 4 5", SteeringError::TooManyFields},
      {"walk 0 0 0 1 2 3 4 5 6 7", SteeringError::TooManyFields},
      {"stop 1 2", SteeringError::TooManyFields},
      {"walk x 0 0", SteeringError::BadNumber},
      {"walk 0.1 0.2 nan", SteeringError::BadNumber},
      {"walk 0.1 0.2 inf", SteeringError::BadNumber},
      {"walk 0.1 0.2 1e999", SteeringError::BadNumber},
      {"walk 0.1, 0.2 0.3", SteeringError::BadNumber},
      {"walk ++1 0 0", SteeringError::BadNumber},
      {"walk 0x1 0 0", SteeringError::BadNumber},
      {"walk 1.5 0 0", SteeringError::OutOfRange},
      {"walk 0 -1.01 0", SteeringError::OutOfRange},
      {"walk 0 0 0 -1", SteeringError::OutOfRange},
      {"walk 0 0 0\n walk 1 0 0", SteeringError::BadCharacter},
      {"fall", SteeringError::MissingField},
      {"fall up", SteeringError::BadDirection},
      {"fall Front", SteeringError::BadDirection},
      {"fall 1", SteeringError::BadDirection},
      {"fall front 1 2", SteeringError::TooManyFields},
      {"fall front -1", SteeringError::OutOfRange},
      {"fall front x", SteeringError::BadNumber},
      {"kick", SteeringError::MissingField},
      {"kick front", SteeringError::BadDirection},
      {"kick Left", SteeringError::BadDirection},
      {"kick left 1 2", SteeringError::TooManyFields},
      {"kick right -1", SteeringError::OutOfRange},
      {std::string("walk 0 0\0 0", 11), SteeringError::BadCharacter},
  };
  for (const auto& [text, error] : cases) {
    const SteeringParse p = parse_steering_datagram(text);
    EXPECT_EQ(p.error, error) << "'" << text << "' gave " << static_cast<int>(p.error);
  }
}

TEST(SteeringInbox, LatestWinsMalformedCountedStaleDropped) {
  SteeringInbox inbox;
  EXPECT_FALSE(inbox.latest().has_value());
  inbox.receive("walk 0.1 0 0");
  inbox.receive("garbage");
  EXPECT_EQ(inbox.latest()->vx_fraction, 0.1);  // malformed ignored
  EXPECT_EQ(inbox.malformed(), 1u);
  EXPECT_EQ(inbox.last_error(), SteeringError::UnknownVerb);
  inbox.receive("walk 0.2 0 0 5.0");
  inbox.receive("walk 0.3 0 0 4.0");             // older game time: reordered, dropped
  EXPECT_EQ(inbox.latest()->vx_fraction, 0.2);
  EXPECT_EQ(inbox.stale(), 1u);
  inbox.receive("walk 0.4 0 0");                 // no game time: arrival order wins
  EXPECT_EQ(inbox.latest()->vx_fraction, 0.4);
  inbox.receive("stop 6");
  EXPECT_EQ(inbox.latest()->verb, SteeringVerb::Stop);
  EXPECT_EQ(inbox.accepted(), 4u);
  EXPECT_EQ(inbox.malformed(), 1u);
}

TEST(SteeringParser, FallTakesADirectionAndAnOptionalGameTime) {
  const std::pair<std::string, FallSide> cases[] = {
      {"fall front", FallSide::Front}, {"fall back\n", FallSide::Back},
      {"fall\tleft", FallSide::Left}, {"fall right 7.5", FallSide::Right}};
  for (const auto& [text, side] : cases) {
    const SteeringParse p = parse_steering_datagram(text);
    ASSERT_TRUE(p.ok()) << text;
    EXPECT_EQ(p.message.verb, SteeringVerb::Fall);
    EXPECT_EQ(p.message.fall, side) << text;
  }
  EXPECT_EQ(parse_steering_datagram("fall right 7.5").message.game_time_s, 7.5);
  EXPECT_FALSE(parse_steering_datagram("fall right").message.game_time_s.has_value());
}

TEST(SteeringInbox, AFallIsHandedOutOnceAndLeavesTheWalkRequestAsItWas) {
  SteeringInbox inbox;
  inbox.receive("walk 0.5 0 0");
  inbox.receive("fall back");
  EXPECT_EQ(inbox.latest()->verb, SteeringVerb::Walk);
  EXPECT_EQ(inbox.latest()->vx_fraction, 0.5);
  EXPECT_EQ(inbox.take_fall(), FallSide::Back);
  EXPECT_FALSE(inbox.take_fall().has_value());
  inbox.receive("fall left");
  inbox.receive("fall right");  // the later one wins
  EXPECT_EQ(inbox.take_fall(), FallSide::Right);
  EXPECT_EQ(inbox.accepted(), 4u);
}

TEST(SteeringInbox, AKickNamesItsFootAndIsHandedOutOnceLikeAFall) {
  EXPECT_EQ(parse_steering_datagram("kick left").message.kick, Side::Left);
  EXPECT_EQ(parse_steering_datagram("kick\tright 3.5\n").message.kick, Side::Right);
  EXPECT_EQ(parse_steering_datagram("kick right 3.5").message.game_time_s, 3.5);
  SteeringInbox inbox;
  inbox.receive("walk 0.5 0 0");
  inbox.receive("kick right");
  EXPECT_EQ(inbox.latest()->verb, SteeringVerb::Walk);
  EXPECT_EQ(inbox.take_kick(), Side::Right);
  EXPECT_FALSE(inbox.take_kick().has_value());
  EXPECT_FALSE(inbox.take_fall().has_value());
}

}  // namespace
}  // namespace strider::walk
