// The team's talk: claims survive the round trip through the say text, fit the server's 20
// characters at their extremes, and nothing else decodes as one; the say slots give every number
// the same share of the clock and never two numbers the same cycle.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "strider/behaviour/team_talk.hpp"

namespace strider::behaviour {
namespace {

TEST(TeamTalk, AClaimSurvivesTheSayText) {
  for (int unum = 1; unum <= 11; ++unum) {
    for (const double cost : {0.0, 0.04, 3.26, 57.5, 99.9}) {
      BallClaim c;
      c.unum = unum;
      c.cost_s = cost;
      const auto text = encode_claim(c);
      ASSERT_TRUE(text) << unum << " " << cost;
      const auto back = decode_claim(text->view());
      ASSERT_TRUE(back) << text->view();
      EXPECT_EQ(back->unum, unum);
      EXPECT_NEAR(back->cost_s, cost, 0.05 + 1e-12);
      EXPECT_FALSE(back->ball_m);
      c.ball_m = Eigen::Vector2d(-14.96, 9.04);
      const auto with_ball = decode_claim(encode_claim(c)->view());
      ASSERT_TRUE(with_ball && with_ball->ball_m);
      EXPECT_NEAR(with_ball->ball_m->x(), -14.96, 0.05 + 1e-12);
      EXPECT_NEAR(with_ball->ball_m->y(), 9.04, 0.05 + 1e-12);
    }
  }
}

TEST(TeamTalk, TheLongestClaimFitsTheServersTwentyCharactersAndOutOfRangeValuesAreClamped) {
  BallClaim c;
  c.unum = 11;
  c.cost_s = 1e9;
  c.ball_m = Eigen::Vector2d(-1e9, -1e9);
  const auto text = encode_claim(c);
  ASSERT_TRUE(text);
  EXPECT_LE(text->view().size(), protocol::kSayMaxChars);
  EXPECT_EQ(text->view(), "S11c999b-327,-327");
  c.cost_s = -3.0;
  EXPECT_NEAR(decode_claim(encode_claim(c)->view())->cost_s, 0.0, 1e-12);
  c.unum = 0;
  EXPECT_FALSE(encode_claim(c));
  c.unum = 12;
  EXPECT_FALSE(encode_claim(c));
}

TEST(TeamTalk, NothingButAClaimDecodes) {
  for (const char* text : {"", "S", "S3", "S3c", "S0c10", "S12c10", "S3c1000", "S3c-1", "S3c10b", "S3c10b1",
                           "S3c10b1,", "S3c10b1,2x", "S3c10x", "s3c10", "S3c10b400,0", "hello", "S 3c10",
                           "S3c10b1,2,3"}) {
    EXPECT_FALSE(decode_claim(text)) << text;
  }
  EXPECT_TRUE(decode_claim("S3c10b1,-2"));
}

TEST(TeamTalk, EachNumberSpeaksTwoCyclesInTwentyTwoAndNeverWithAnother) {
  std::array<int, 12> turns{};
  for (int cycle = 0; cycle < 22 * 50; ++cycle) {
    // The game clock as the server prints it: two decimals.
    const double t = std::stod(std::to_string(cycle * 0.02).substr(0, std::to_string(cycle * 0.02).find('.') + 3));
    int speakers = 0;
    for (int unum = 1; unum <= 11; ++unum) {
      if (!is_say_slot(t, unum)) continue;
      ++speakers;
      ++turns[static_cast<std::size_t>(unum)];
    }
    EXPECT_EQ(speakers, 1) << "t " << t;
  }
  for (int unum = 1; unum <= 11; ++unum) EXPECT_EQ(turns[static_cast<std::size_t>(unum)], 100) << unum;
  EXPECT_FALSE(is_say_slot(-1.0, 1));
  EXPECT_FALSE(is_say_slot(1.0, 0));
}

}  // namespace
}  // namespace strider::behaviour
