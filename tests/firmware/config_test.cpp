// config/botlab.yaml's firmware section equals the compiled-in defaults.
#include <gtest/gtest.h>

#include "common/params.hpp"
#include "firmware/host/config.hpp"

TEST(FirmwareConfig, RepoConfigEqualsTheDefaults) {
  botlab::firmware::FirmwareConfig defaults, loaded;
  // Perturb, so that a section missing from the file would show.
  loaded.control.wheel.kp_left = -1.0;
  loaded.plant.ticks_per_rev = -1.0;
  loaded.calibration.levels = -1;
  botlab::params::apply_yaml_file(std::string(BOTLAB_REPO_DIR) + "/config/botlab.yaml", "firmware",
                                  botlab::params::fields_of(loaded));
  EXPECT_EQ(botlab::params::dump_yaml("firmware", botlab::params::fields_of(loaded)),
            botlab::params::dump_yaml("firmware", botlab::params::fields_of(defaults)));
}

TEST(FirmwareConfig, DefaultsAreTheReportsValues) {
  botlab::firmware::FirmwareConfig c;
  EXPECT_DOUBLE_EQ(c.control.wheel.kp_left, 0.11);
  EXPECT_DOUBLE_EQ(c.control.wheel.ki_right, 0.09);
  EXPECT_DOUBLE_EQ(c.control.body.kp_angular, 0.12);
  EXPECT_DOUBLE_EQ(c.control.wheel.pwm_slew_per_tick, 0.05);
  EXPECT_DOUBLE_EQ(c.plant.right_itrcpt_pos, 0.071);
  EXPECT_DOUBLE_EQ(c.plant.ticks_per_rev, 3744.0);
}
