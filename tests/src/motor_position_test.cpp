#include "motor_position.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lab2road {
namespace {

TEST(MotorPosition, EachPositionTurnsWithItsShaft) {
  const DrivelineSpeeds speeds{200.0, 190.0, 95.0, 30.0};
  EXPECT_DOUBLE_EQ(motor_speed_at_position_radps(MotorPosition::p0, speeds, 2.5), 500.0);
  EXPECT_DOUBLE_EQ(motor_speed_at_position_radps(MotorPosition::p1, speeds, 1.0), 200.0);
  EXPECT_DOUBLE_EQ(motor_speed_at_position_radps(MotorPosition::p2, speeds, 1.0), 190.0);
  EXPECT_DOUBLE_EQ(motor_speed_at_position_radps(MotorPosition::p3, speeds, 2.0), 190.0);
  EXPECT_DOUBLE_EQ(motor_speed_at_position_radps(MotorPosition::p4, speeds, 9.0), 270.0);
}

TEST(MotorPosition, OnlyTheEngineSidePositionsTurnWithTheEngine) {
  EXPECT_TRUE(turns_with_engine(MotorPosition::p0));
  EXPECT_TRUE(turns_with_engine(MotorPosition::p1));
  for (const auto p : {MotorPosition::p2, MotorPosition::p3, MotorPosition::p4}) EXPECT_FALSE(turns_with_engine(p));
  EXPECT_TRUE(before_gearbox(MotorPosition::p2));
  EXPECT_FALSE(before_gearbox(MotorPosition::p3));
}

TEST(MotorPosition, NamesRoundTrip) {
  for (const char* name : kMotorPositionNames) {
    const auto position = motor_position_from_name(name);
    ASSERT_TRUE(position.has_value()) << name;
    EXPECT_EQ(std::string(to_string(*position)), name);
  }
  EXPECT_FALSE(motor_position_from_name("P5").has_value());
}

}  // namespace
}  // namespace lab2road
