// The application layer: scenario parsing and validation, --times, JSON/table/CSV output and
// the solve command (app/).

#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/commands.hpp"
#include "app/optimize_command.hpp"
#include "app/output.hpp"
#include "app/scenario.hpp"
#include "app/toml_input.hpp"
#include "expect_close.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/single_train_solver.hpp"

namespace ttsep::app {
namespace {

// The seed scenario with every number written out; tests replace single lines of it.
const std::string kSeed = R"(name = "seed-example"
[track]
signals = [0.0, 20000.0, 84000.0, 132000.0, 144000.0]
[leader]
power = 3.0
brake = 0.3
resistance = [6.75e-3, 0.0, 5e-5]
journey_time = 7200.0
[follower]
power = 3.0
brake = 0.3
resistance = [6.75e-3, 0.0, 5e-5]
depart = 1200.0
journey_time = 7200.0
[times]
s = [0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0]
)";

// kSeed with the first occurrence of `from` (after `after`, if given) replaced by `to`.
std::string replaced(const std::string& from, const std::string& to, const std::string& after = "") {
  std::string text = kSeed;
  const std::size_t start = after.empty() ? 0 : text.find(after);
  EXPECT_NE(start, std::string::npos) << after;
  const std::size_t pos = text.find(from, start);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// Parsing `text` throws a ScenarioError whose message contains every one of `parts`.
void expect_error(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    (void)parse_scenario(text, "case.toml");
    ADD_FAILURE() << "no ScenarioError for:\n" << text;
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("case.toml"), std::string::npos) << "source not named: " << msg;
    for (const std::string& part : parts) {
      EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

void expect_seed_numbers(const Scenario& sc) {
  EXPECT_EQ(sc.name, "seed-example");
  ASSERT_EQ(sc.track.signals_m, (std::vector<double>{0.0, 20000.0, 84000.0, 132000.0, 144000.0}));
  EXPECT_EQ(sc.n_sections(), 4);
  for (const Train* t : {&sc.leader, &sc.follower}) {
    EXPECT_EQ(t->power_w_per_kg, 3.0);
    EXPECT_EQ(t->brake_mps2, 0.3);
    EXPECT_EQ(t->r0_mps2, 6.75e-3);
    EXPECT_EQ(t->r1_per_s, 0.0);
    EXPECT_EQ(t->r2_per_m, 5e-5);
  }
  EXPECT_EQ(sc.leader_journey_s, 7200.0);
  EXPECT_EQ(sc.follower_depart_s, 1200.0);
  EXPECT_EQ(sc.follower_journey_s, 7200.0);
  EXPECT_EQ(sc.follower_arrive_s(), 8400.0);
  ASSERT_TRUE(sc.times.has_value());
  EXPECT_EQ(*sc.times, (std::vector<double>{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0}));
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ttsep_test_app_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// ---------------------------------------------------------------------------------------------
// Scenario parsing

TEST(AppScenario, SeedTextGivesTheSeedNumbers) { expect_seed_numbers(parse_scenario(kSeed, "seed")); }

TEST(AppScenario, EmbeddedDefaultIsTheSeed) {
  expect_seed_numbers(default_scenario());
  EXPECT_NE(default_scenario_toml().find("[times]"), std::string_view::npos);
}

TEST(AppScenario, LoadsAFile) {
  const std::string path = temp_path("seed.toml");
  write_file(path, kSeed);
  expect_seed_numbers(load_scenario(path));
  std::filesystem::remove(path);
}

TEST(AppScenario, MissingFileIsAScenarioErrorNamingThePath) {
  try {
    (void)load_scenario("/nonexistent/dir/x.toml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.toml"), std::string::npos);
  }
}

TEST(AppScenario, IntegersAreAcceptedForFloats) {
  std::string text = R"(name = "ints"
[track]
signals = [0, 20000, 84000, 132000, 144000]
[leader]
power = 3
brake = 1
resistance = [6.75e-3, 0, 5e-5]
journey_time = 7200
[follower]
power = 3
brake = 1
resistance = [6.75e-3, 0, 5e-5]
depart = 1200
journey_time = 7200
[times]
s = [0, 1200, 3600, 6000, 7200, 8400]
)";
  const Scenario sc = parse_scenario(text, "ints.toml");
  EXPECT_EQ(sc.track.signals_m[2], 84000.0);
  EXPECT_EQ(sc.leader.power_w_per_kg, 3.0);
  EXPECT_EQ(sc.follower.brake_mps2, 1.0);
  EXPECT_EQ(sc.follower.r1_per_s, 0.0);
  EXPECT_EQ((*sc.times)[5], 8400.0);
}

TEST(AppScenario, TimesAreOptionalAndNameDefaultsToTheFileStem) {
  std::string text = kSeed.substr(0, kSeed.find("[times]"));
  text.erase(0, text.find('\n') + 1);  // drop the name line
  const Scenario sc = parse_scenario(text, "/some/dir/my-line.toml");
  EXPECT_FALSE(sc.times.has_value());
  EXPECT_EQ(sc.name, "my-line");
}

TEST(AppScenarioErrors, UnknownKeys) {
  expect_error(replaced("power = 3.0", "powr = 3.0"), {"unknown key 'leader.powr'"});
  expect_error(replaced("depart = 1200.0", "depart = 1200.0\ncolour = \"red\""),
               {"unknown key 'follower.colour'"});
  expect_error("colour = 1\n" + kSeed, {"unknown key 'colour'"});
  expect_error(replaced("\ns = [", "\nt = 3\ns = ["), {"unknown key 'times.t'"});
  expect_error(replaced("[track]\n", "[track]\nlength = 5\n"), {"unknown key 'track.length'"});
  expect_error(kSeed + "[leader.extra]\nx = 1\n", {"unknown key 'leader.extra'"});
}

TEST(AppScenarioErrors, MissingKeys) {
  expect_error(replaced("brake = 0.3\n", ""), {"leader.brake", "missing"});
  expect_error(replaced("depart = 1200.0\n", ""), {"follower.depart", "missing"});
  expect_error(replaced("journey_time = 7200.0\n", "", "[follower]"),
               {"follower.journey_time", "missing"});
  expect_error(replaced("signals = [0.0, 20000.0, 84000.0, 132000.0, 144000.0]\n", ""),
               {"track.signals", "missing"});
  std::string no_follower = kSeed.substr(0, kSeed.find("[follower]")) +
                            kSeed.substr(kSeed.find("[times]"));
  expect_error(no_follower, {"follower", "missing"});
  expect_error(replaced("\ns = [", "\nq = ["), {"times"});
}

TEST(AppScenarioErrors, BadTrainValues) {
  expect_error(replaced("power = 3.0", "power = -3"),
               {"leader.power = -3", "must be finite and > 0"});
  expect_error(replaced("power = 3.0", "power = nan"), {"leader.power = nan"});
  expect_error(replaced("power = 3.0", "power = inf", "[follower]"), {"follower.power = inf"});
  expect_error(replaced("brake = 0.3", "brake = 0", "[follower]"), {"follower.brake = 0"});
  expect_error(replaced("resistance = [6.75e-3, 0.0, 5e-5]", "resistance = [6.75e-3, 0.0, -5e-5]",
                        "[follower]"),
               {"follower.resistance[2] = -5e-05"});
  expect_error(replaced("resistance = [6.75e-3, 0.0, 5e-5]", "resistance = [6.75e-3, 0.0]"),
               {"leader.resistance", "2 entries"});
  expect_error(replaced("resistance = [6.75e-3, 0.0, 5e-5]", "resistance = [6.75e-3, 0.0, 0.0]"),
               {"leader.resistance", "r1 + r2"});
  expect_error(replaced("journey_time = 7200.0", "journey_time = 0"),
               {"leader.journey_time = 0"});
  expect_error(replaced("depart = 1200.0", "depart = -1"), {"follower.depart = -1"});
}

TEST(AppScenarioErrors, WrongTypes) {
  expect_error(replaced("power = 3.0", "power = \"3\""),
               {"leader.power = \"3\"", "expected a number"});
  expect_error(replaced("power = 3.0", "power = true"), {"leader.power = true"});
  expect_error(replaced("signals = [0.0, 20000.0,", "signals = [0.0, \"20km\","),
               {"track.signals[1] = \"20km\""});
  expect_error(replaced("signals = [0.0, 20000.0, 84000.0, 132000.0, 144000.0]", "signals = 5"),
               {"track.signals = 5", "expected an array"});
  expect_error(replaced("name = \"seed-example\"", "name = 7"), {"name = 7", "expected a string"});
  expect_error("leader = 3\n" + kSeed.substr(0, kSeed.find("[leader]")) +
                   kSeed.substr(kSeed.find("[follower]")),
               {"leader = 3", "expected a table"});
}

TEST(AppScenarioErrors, BadSignals) {
  expect_error(replaced("84000.0", "20000.0"),
               {"track.signals[2] = 20000", "strictly increasing"});
  expect_error(replaced("84000.0", "10000.0"), {"track.signals[2] = 10000"});
  expect_error(replaced("signals = [0.0,", "signals = [5.0,"), {"track.signals[0] = 5"});
  expect_error(replaced("signals = [0.0, 20000.0, 84000.0, 132000.0, 144000.0]", "signals = [0.0]"),
               {"track.signals", "1 entries"});
  expect_error(replaced("132000.0", "nan"), {"track.signals[3] = nan"});
}

TEST(AppScenarioErrors, BadTimes) {
  expect_error(replaced("s = [0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0]",
                        "s = [0.0, 1200.0, 3600.0, 7200.0, 8400.0]"),
               {"times.s has 5 entries, expected 6 (s_0..s_{n+1})"});
  expect_error(replaced("6000.0, 7200.0, 8400.0", "3500.0, 7200.0, 8400.0"),
               {"times.s[3] = 3500", "strictly increasing"});
  expect_error(replaced("\ns = [0.0,", "\ns = [10.0,"), {"times.s[0] = 10"});
  expect_error(replaced("\ns = [0.0, 1200.0", "\ns = [0.0, 1300.0"),
               {"times.s[1] = 1300", "follower.depart = 1200"});
  expect_error(replaced("7200.0, 8400.0]", "7100.0, 8400.0]"),
               {"times.s[4] = 7100", "leader.journey_time = 7200"});
  expect_error(replaced("7200.0, 8400.0]", "7200.0, 8500.0]"),
               {"times.s[5] = 8500", "8400"});
  // Matching journey times changed instead: still consistent.
  EXPECT_NO_THROW(parse_scenario(
      replaced("7200.0, 8400.0]", "7200.0, 8500.0]").replace(kSeed.rfind("journey_time = 7200.0"),
                                                            21, "journey_time = 7300.0"),
      "ok.toml"));
}

TEST(AppScenarioErrors, TomlSyntaxErrorNamesTheSource) {
  expect_error(replaced("power = 3.0", "power = = 3.0"), {"parse error"});
  expect_error(kSeed + "[leader]\n", {"parse error"});  // redefined table
}

// ---------------------------------------------------------------------------------------------
// Real lines (docs/real-lines.md): track profiles and the train's mass, rho, limits and
// absolute units

// A graded, limited line and a real train in absolute units (the VIRM6 of TTOBench, rounded).
const std::string kRealLine = R"(name = "real"
[track]
signals = [0, 2000, 5000, 9000]
gradient = [[0, 2.5], [1500, -4], [6000.5, 0]]
speed_limit = [[0, 140], [4000, 100]]
[leader]
mass = 391000
rho = 0.06
power_w = 2157000
brake = 0.66
davis_n = [5854, 74.16, 12.96]
max_force_n = 213900
max_speed = 140
journey_time = 600
[follower]
power = 3.0
brake = 0.3
resistance = [6.75e-3, 0.0, 5e-5]
depart = 300
journey_time = 700
)";

std::string real_replaced(const std::string& from, const std::string& to) {
  std::string text = kRealLine;
  const std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(AppRealLine, ProfilesAndAbsoluteUnitsArePerUnitEffectiveMass) {
  const Scenario sc = parse_scenario(kRealLine, "real.toml");
  EXPECT_EQ(sc.track.gradients, (std::vector<GradientChange>{{0, 2.5}, {1500, -4}, {6000.5, 0}}));
  ASSERT_EQ(sc.track.speed_limits.size(), 2u);
  EXPECT_EQ(sc.track.speed_limits[0].start_m, 0.0);
  EXPECT_EQ(sc.track.speed_limits[1].start_m, 4000.0);
  EXPECT_CLOSE(sc.track.speed_limits[0].limit_mps, 140.0 * 1000.0 / 3600.0, 1e-15);
  EXPECT_CLOSE(sc.track.speed_limits[1].limit_mps, 100.0 * 1000.0 / 3600.0, 1e-15);
  const Train& t = sc.leader;
  const double m_eff = 391000.0 * 1.06;  // kg
  EXPECT_EQ(t.mass_kg, 391000.0);
  EXPECT_EQ(t.rotating_mass_factor, 0.06);
  EXPECT_CLOSE(t.power_w_per_kg, 2157000.0 / m_eff, 1e-15);
  EXPECT_EQ(t.brake_mps2, 0.66);
  EXPECT_CLOSE(t.r0_mps2, 5854.0 / m_eff, 1e-15);
  EXPECT_CLOSE(t.r1_per_s, 74.16 / m_eff, 1e-15);
  EXPECT_CLOSE(t.r2_per_m, 12.96 / m_eff, 1e-15);
  EXPECT_CLOSE(t.force_limit_mps2, 213900.0 / m_eff, 1e-15);
  EXPECT_CLOSE(t.max_speed_mps, 140.0 / 3.6, 1e-15);
  // The whole train's energy: J per kg of effective mass times m (1 + rho), in kWh.
  EXPECT_CLOSE(t.energy_kwh(3.6e6 / m_eff), 1.0, 1e-15);
  // The follower gave none of the new keys: the seed's train, bit for bit.
  EXPECT_EQ(sc.follower, default_scenario().leader);
  EXPECT_TRUE(sc.follower.is_power_limited_only());
  EXPECT_EQ(sc.follower.mass_kg, 0.0);
  EXPECT_EQ(sc.follower.rotating_mass_factor, 0.0);
}

TEST(AppRealLine, SeedKeysAloneGiveTodaysModel) {
  const Scenario sc = parse_scenario(kSeed, "seed");
  EXPECT_TRUE(sc.track.gradients.empty());
  EXPECT_TRUE(sc.track.speed_limits.empty());
  EXPECT_TRUE(sc.track.is_level());
  EXPECT_FALSE(sc.track.has_speed_limits());
  for (const Train* t : {&sc.leader, &sc.follower}) {
    EXPECT_EQ(*t, Train{});
    EXPECT_TRUE(std::isnan(t->energy_kwh(1.0)));  // no mass: no kWh
  }
}

TEST(AppRealLine, PerUnitAndAbsoluteKeysGiveTheSameTrain) {
  const Scenario absolute = parse_scenario(kRealLine, "a");
  const Train& a = absolute.leader;
  const double m_eff = 391000.0 * 1.06;
  std::string per_unit = real_replaced("power_w = 2157000", "power = " + format_number(a.power_w_per_kg));
  per_unit.replace(per_unit.find("davis_n = [5854, 74.16, 12.96]"), 30,
                   "resistance = [" + format_number(a.r0_mps2) + ", " + format_number(a.r1_per_s) + ", " +
                       format_number(a.r2_per_m) + "]");
  per_unit.replace(per_unit.find("max_force_n = 213900"), 20, "max_force = " + format_number(a.force_limit_mps2));
  per_unit.replace(per_unit.find("brake = 0.66"), 12, "brake_n = " + format_number(0.66 * m_eff));
  const Train b = parse_scenario(per_unit, "b").leader;
  EXPECT_EQ(b.power_w_per_kg, a.power_w_per_kg);
  EXPECT_EQ(b.r0_mps2, a.r0_mps2);
  EXPECT_EQ(b.r1_per_s, a.r1_per_s);
  EXPECT_EQ(b.r2_per_m, a.r2_per_m);
  EXPECT_EQ(b.force_limit_mps2, a.force_limit_mps2);
  EXPECT_CLOSE(b.brake_mps2, 0.66, 1e-15);
  // In a fleet the same keys are read.
  const std::string fleet = "[track]\nsignals = [0, 9000]\n[[train]]\nmass = 1e5\npower_w = 3e5\nbrake = 0.5\n"
                            "davis_n = [1000, 0, 5]\nmax_speed = 90\njourney_time = 900\n[[train]]\npower = 3\n"
                            "brake = 0.3\nresistance = [6.75e-3, 0, 5e-5]\ndepart = 100\njourney_time = 900\n";
  const Scenario f = parse_scenario(fleet, "fleet");
  EXPECT_EQ(f.trains[0].train.power_w_per_kg, 3.0);
  EXPECT_EQ(f.trains[0].train.r0_mps2, 0.01);
  EXPECT_CLOSE(f.trains[0].train.max_speed_mps, 25.0, 1e-15);
}

TEST(AppRealLine, BadProfilesNameTheFieldAndValue) {
  const auto grad = [](const std::string& rows) {
    return real_replaced("gradient = [[0, 2.5], [1500, -4], [6000.5, 0]]", "gradient = " + rows);
  };
  const auto limit = [](const std::string& rows) {
    return real_replaced("speed_limit = [[0, 140], [4000, 100]]", "speed_limit = " + rows);
  };
  expect_error(grad("[[0, 1], [3000, 2], [2000, 3]]"), {"track.gradient[2] position = 2000", "not greater", "sorted"});
  expect_error(grad("[[0, 1], [3000, 2], [3000, 3]]"), {"track.gradient[2] position = 3000", "must not overlap"});
  expect_error(grad("[[0, 1], [9000, 2]]"), {"track.gradient[1] position = 9000", "outside the line [0, 9000)"});
  expect_error(grad("[[0, 1], [-5, 2]]"), {"track.gradient[1] position = -5"});
  expect_error(grad("[[100, 1]]"), {"track.gradient[0] position = 100", "first row must be at x_0 = 0"});
  expect_error(grad("[[0, nan]]"), {"track.gradient[0] per mille = nan", "must be finite"});
  expect_error(grad("[[0, 1], [inf, 2]]"), {"track.gradient[1] position = inf", "must be finite"});
  expect_error(grad("[[0, 1e4]]"), {"track.gradient[0] per mille = 10000", "[-1000, 1000]"});
  expect_error(grad("[[0, 1, 2]]"), {"track.gradient[0] = [ 0, 1, 2 ]", "expected a row [position m, per mille]"});
  expect_error(grad("[0, 1]"), {"track.gradient[0] = 0", "expected a row"});
  expect_error(grad("[]"), {"track.gradient = []", "at least one row"});
  expect_error(grad("5"), {"track.gradient = 5", "expected an array of rows"});
  expect_error(grad("[[0, \"steep\"]]"), {"track.gradient[0] per mille = \"steep\"", "expected a number"});
  expect_error(limit("[[0, -80]]"), {"track.speed_limit[0] km/h = -80", "must be > 0"});
  expect_error(limit("[[0, 0]]"), {"track.speed_limit[0] km/h = 0", "must be > 0"});
  expect_error(limit("[[0, inf]]"), {"track.speed_limit[0] km/h = inf", "must be finite"});
  expect_error(limit("[[0, 140], [4000, 100], [2000, 80]]"), {"track.speed_limit[2] position = 2000", "sorted"});
  expect_error(limit("[[0, 140], [9500, 100]]"), {"track.speed_limit[1] position = 9500", "outside the line"});
}

TEST(AppRealLine, BadTrainKeysNameTheFieldAndValue) {
  expect_error(real_replaced("mass = 391000\n", ""),
               {"leader.power_w is in absolute units and needs leader.mass (kg)"});
  expect_error(real_replaced("power_w = 2157000", "power_w = 2157000\npower = 3"),
               {"leader.power and leader.power_w both given"});
  expect_error(real_replaced("davis_n = [5854, 74.16, 12.96]", "davis_n = [5854, 74.16, 12.96]\nresistance = [0.01, 0, 1e-5]"),
               {"leader.resistance and leader.davis_n both given"});
  expect_error(real_replaced("max_force_n = 213900", "max_force_n = 213900\nmax_force = 1"),
               {"leader.max_force and leader.max_force_n both given"});
  expect_error(real_replaced("brake = 0.66", "brake = 0.66\nbrake_n = 1e5"), {"leader.brake and leader.brake_n both given"});
  expect_error(real_replaced("power_w = 2157000\n", ""), {"missing required key 'leader.power' (or 'leader.power_w'"});
  expect_error(real_replaced("mass = 391000", "mass = -1"), {"leader.mass = -1", "must be finite and > 0"});
  expect_error(real_replaced("mass = 391000", "mass = nan"), {"leader.mass = nan"});
  expect_error(real_replaced("rho = 0.06", "rho = 6"), {"leader.rho = 6", "outside the supported range [0, 1]"});
  expect_error(real_replaced("rho = 0.06", "rho = -0.1"), {"leader.rho = -0.1", "must be finite and >= 0"});
  expect_error(real_replaced("max_speed = 140", "max_speed = -140"), {"leader.max_speed = -140", "must be finite and > 0"});
  expect_error(real_replaced("max_speed = 140", "max_speed = inf"), {"leader.max_speed = inf"});
  expect_error(real_replaced("max_force_n = 213900", "max_force_n = -1"), {"leader.max_force_n = -1", "> 0"});
  expect_error(real_replaced("max_force_n = 213900", "max_force_n = 1000"),
               {"leader.max_force_n = 1000", "must exceed the resistance at rest", "cannot start"});
  expect_error(real_replaced("power_w = 2157000", "power_w = 2157"),
               {"leader.power_w = 2157 W is ", "W/kg per unit effective mass", "[0.1, 100] W/kg"});
  expect_error(real_replaced("davis_n = [5854, 74.16, 12.96]", "davis_n = [5854, 74.16, -1]"),
               {"leader.davis_n[2] = -1", "must be finite and >= 0"});
  expect_error(real_replaced("davis_n = [5854, 74.16, 12.96]", "davis_n = [5854, 74.16]"),
               {"leader.davis_n has 2 entries, expected 3"});
  expect_error(real_replaced("davis_n = [5854, 74.16, 12.96]", "davis_n = [5854, 0, 0]"), {"leader.davis_n", "B + C must be > 0"});
  expect_error(real_replaced("max_speed = 140", "max_speed = \"fast\""), {"leader.max_speed = \"fast\"", "expected a number"});
}

// With masses, solve and optimize report the whole trains' energies in kWh; the J/kg are those
// of the same trains without mass (on level track rho changes nothing but the kWh).
TEST(AppRealLine, EnergyKwhWhereAMassIsGiven) {
  const std::string with_mass = replaced("power = 3.0\n", "power = 3.0\nmass = 4e5\nrho = 0.06\n");
  const std::string both = replaced("power = 3.0\n", "power = 3.0\nmass = 4e5\nrho = 0.06\n")
                               .replace(with_mass.find("power = 3.0\n", with_mass.find("[follower]")), 12,
                                        "power = 3.0\nmass = 2.5e5\n");
  const auto solve_json = [](const std::string& text, const std::string& name) {
    const std::string path = temp_path(name);
    write_file(path, text);
    SolveArgs args;
    args.scenario_path = path;
    args.json = true;
    std::ostringstream out, err;
    EXPECT_EQ(run_solve(args, out, err), kExitOk) << err.str();
    return nlohmann::json::parse(out.str());
  };
  const nlohmann::json seed = solve_json(kSeed, "kwh-seed.toml");
  EXPECT_EQ(seed.dump().find("kwh"), std::string::npos);  // no mass: today's output
  const nlohmann::json one = solve_json(with_mass, "kwh-one.toml");
  const double e1 = seed["leader"]["energy"].get<double>(), e2 = seed["follower"]["energy"].get<double>();
  EXPECT_EQ(one["leader"]["energy"].get<double>(), e1);
  EXPECT_CLOSE(one["leader"]["energy_kwh"].get<double>(), e1 * 4e5 * 1.06 / 3.6e6, 1e-15);
  EXPECT_FALSE(one["follower"].contains("energy_kwh"));
  EXPECT_FALSE(one.contains("total_energy_kwh"));  // the follower has no mass
  const nlohmann::json two = solve_json(both, "kwh-both.toml");
  EXPECT_CLOSE(two["follower"]["energy_kwh"].get<double>(), e2 * 2.5e5 / 3.6e6, 1e-15);
  EXPECT_CLOSE(two["total_energy_kwh"].get<double>(), e1 * 4e5 * 1.06 / 3.6e6 + e2 * 2.5e5 / 3.6e6, 1e-15);

  // Tables: the whole train's energy beside the J/kg, the total where every train has a mass.
  const std::string path = temp_path("kwh-both.toml");
  SolveArgs args;
  args.scenario_path = path;
  std::ostringstream out, err;
  ASSERT_EQ(run_solve(args, out, err), kExitOk) << err.str();
  char kwh[64];
  std::snprintf(kwh, sizeof kwh, " J/kg (m^2/s^2) = %.3f kWh, ", e1 * 4e5 * 1.06 / 3.6e6);
  EXPECT_NE(out.str().find(kwh), std::string::npos) << out.str();
  std::snprintf(kwh, sizeof kwh, " = %.3f kWh\n", two["total_energy_kwh"].get<double>());
  EXPECT_NE(out.str().find(kwh), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("m = 4e+05 kg, rho = 0.06"), std::string::npos) << out.str();

  // optimize: per train and in total, from its own optimum's energies.
  OptimizeArgs opt;
  opt.scenario_path = path;
  opt.no_lcm = true;
  opt.quiet = true;
  opt.json = true;
  std::ostringstream jout, jerr;
  ASSERT_EQ(run_optimize(opt, jout, jerr), kExitOk) << jerr.str();
  const nlohmann::json j = nlohmann::json::parse(jout.str());
  const double j1 = j["leader"]["energy"].get<double>(), j2 = j["follower"]["energy"].get<double>();
  EXPECT_CLOSE(j["leader"]["energy_kwh"].get<double>(), j1 * 4e5 * 1.06 / 3.6e6, 1e-15);
  EXPECT_CLOSE(j["trains"][1]["energy_kwh"].get<double>(), j2 * 2.5e5 / 3.6e6, 1e-15);
  EXPECT_CLOSE(j["total_energy_kwh"].get<double>(), j1 * 4e5 * 1.06 / 3.6e6 + j2 * 2.5e5 / 3.6e6, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// --times

TEST(AppTimesList, ParsesNumbers) {
  EXPECT_EQ(parse_times_list("0,1200, 3600 ,6000,7200,8400"),
            (std::vector<double>{0, 1200, 3600, 6000, 7200, 8400}));
  EXPECT_EQ(parse_times_list("1e3,+2.5,-1"), (std::vector<double>{1000, 2.5, -1}));
  EXPECT_EQ(parse_times_list("42"), (std::vector<double>{42}));
}

TEST(AppTimesList, ErrorsNameTheItem) {
  auto expect_bad = [](const std::string& text, std::initializer_list<std::string> parts) {
    try {
      (void)parse_times_list(text);
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const ScenarioError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("--times"), std::string::npos) << msg;
      for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << p << " in " << msg;
    }
  };
  expect_bad("0,abc,5", {"item 2", "'abc'"});
  expect_bad("0,,5", {"item 2"});
  expect_bad("0,5,", {"item 3"});
  expect_bad("0,12x", {"'12x'"});
  expect_bad("0,nan", {"'nan'"});
  expect_bad("0,inf", {"'inf'"});
  expect_bad("", {"empty"});
  expect_bad("0;5", {"'0;5'"});
}

TEST(AppTimesList, ValidatedAgainstTheScenario) {
  const Scenario sc = default_scenario();
  EXPECT_NO_THROW(validate_times(sc, {0, 1200, 3000, 5000, 7200, 8400}, "--times"));
  try {
    validate_times(sc, {0, 1200, 3000, 7200, 8400}, "--times");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("--times has 5 entries, expected 6"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(validate_times(sc, {0, 1200, 3000, 3000, 7200, 8400}, "--times"), ScenarioError);
  EXPECT_THROW(validate_times(sc, {0, 1200, 3000, 5000, 7200 + 1e-6, 8400}), ScenarioError);
  EXPECT_NO_THROW(validate_times(sc, {0, 1200, 3000, 5000, 7200 + 1e-10, 8400}));
}

TEST(AppWindows, FromScenario) {
  const Scenario sc = default_scenario();
  const TimeWindows l = leader_windows(sc, sc.times);
  const TimeWindows f = follower_windows(sc, sc.times);
  EXPECT_EQ(l.depart_s, 0.0);
  EXPECT_EQ(l.arrive_s, 7200.0);
  EXPECT_EQ(f.depart_s, 1200.0);
  EXPECT_EQ(f.arrive_s, 8400.0);
  ASSERT_EQ(l.latest_s.size(), 5u);
  ASSERT_EQ(f.earliest_s.size(), 5u);
  EXPECT_EQ(l.latest_s[2], 3600.0);    // t1(x_2) <= s_2
  EXPECT_EQ(f.earliest_s[2], 6000.0);  // t2(x_2) >= s_3
  const TimeWindows lu = leader_windows(sc, std::nullopt);
  const TimeWindows fu = follower_windows(sc, std::nullopt);
  EXPECT_EQ(lu.arrive_s, 7200.0);
  EXPECT_EQ(fu.depart_s, 1200.0);
  EXPECT_EQ(fu.arrive_s, 8400.0);
  for (int j = 1; j < 4; ++j) {
    EXPECT_FALSE(lu.has_latest(j));
    EXPECT_FALSE(fu.has_earliest(j));
  }
}

// ---------------------------------------------------------------------------------------------
// Output

Strategy hand_built_optimal() {
  Strategy s;
  s.status = SolveStatus::kOptimal;
  s.message = "ok";
  s.energy = 4334.387;
  s.hold_speeds_mps = {23.5, 23.5, std::numeric_limits<double>::quiet_NaN(), 10.9};
  s.signal_speeds_mps = {0.0, 23.5, 21.9, 15.9, 0.0};
  s.signal_times_s = {0.0, 882.0, 3600.0, 6000.0, 7200.0};
  s.brake_speed_mps = 5.27;
  s.active = {2, 3};
  s.active_bound = {BoundKind::kLatest, BoundKind::kLatest};
  s.d_energy_d_earliest = {0, 0, 0, 0, 0};
  s.d_energy_d_latest = {0, 0, -0.25, -0.5, 0};
  s.d_energy_d_depart = 0.1;
  s.d_energy_d_arrive = -0.2;
  s.phases = {{PhaseKind::kPower, 0, 1500, 0, 23.5, 0, 120, 360},
              {PhaseKind::kHold, 1500, 140000, 23.5, 23.5, 120, 7000, 3900},
              {PhaseKind::kBrake, 140000, 144000, 23.5, 0, 7000, 7200, 0}};
  return s;
}

TEST(AppJson, OptimalStrategyHasTheRequiredKeys) {
  const nlohmann::json j = strategy_to_json(hand_built_optimal());
  for (const char* key : {"feasible", "status", "message", "energy", "hold_speeds",
                          "signal_speeds", "brake_speed", "times", "active", "active_bounds",
                          "sensitivities", "phases"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j.contains("violation"));
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["status"], to_string(SolveStatus::kOptimal));
  EXPECT_EQ(j["energy"].get<double>(), 4334.387);
  ASSERT_EQ(j["hold_speeds"].size(), 4u);
  EXPECT_TRUE(j["hold_speeds"][2].is_null());
  EXPECT_EQ(j["hold_speeds"][0].get<double>(), 23.5);
  EXPECT_EQ(j["signal_speeds"], nlohmann::json({23.5, 21.9, 15.9}));  // x_1..x_{n-1}
  EXPECT_EQ(j["times"].size(), 5u);
  EXPECT_EQ(j["active"], nlohmann::json({2, 3}));
  EXPECT_EQ(j["active_bounds"][0], to_string(BoundKind::kLatest));
  const auto& sens = j["sensitivities"];
  EXPECT_EQ(sens["earliest"].size(), 5u);
  EXPECT_EQ(sens["latest"].size(), 5u);
  EXPECT_EQ(sens["latest"][3].get<double>(), -0.5);
  EXPECT_EQ(sens["depart"].get<double>(), 0.1);
  EXPECT_EQ(sens["arrive"].get<double>(), -0.2);
  ASSERT_EQ(j["phases"].size(), 3u);
  for (const char* key :
       {"kind", "x_start", "x_end", "v_start", "v_end", "t_start", "t_end", "energy"}) {
    EXPECT_TRUE(j["phases"][1].contains(key)) << key;
  }
  EXPECT_EQ(j["phases"][1]["kind"], to_string(PhaseKind::kHold));
  EXPECT_EQ(j["phases"][1]["x_end"].get<double>(), 140000.0);
  // Round trip through text: NaN must not leak out as an invalid token.
  EXPECT_FALSE(nlohmann::json::parse(j.dump()).is_discarded());
}

TEST(AppJson, InfeasibleStrategyHasNullEnergyAndAViolation) {
  Strategy s = hand_built_optimal();
  s.status = SolveStatus::kInfeasible;
  s.message = "latest time at x_2 cannot be met";
  s.violation = {2, BoundKind::kLatest, 37.5};
  const nlohmann::json j = strategy_to_json(s);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_TRUE(j.contains("energy"));
  EXPECT_TRUE(j["energy"].is_null());
  EXPECT_EQ(j["message"], s.message);
  ASSERT_TRUE(j.contains("violation"));
  EXPECT_EQ(j["violation"]["signal"], 2);
  EXPECT_EQ(j["violation"]["bound"], to_string(BoundKind::kLatest));
  EXPECT_EQ(j["violation"]["seconds"].get<double>(), 37.5);
}

TEST(AppJson, UnsolvedStrategyHasNullEnergyAndNoViolation) {
  Strategy s;  // kNotConverged by default
  s.energy = 123.0;
  s.message = "Newton failed";
  const nlohmann::json j = strategy_to_json(s);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_TRUE(j["energy"].is_null());
  EXPECT_FALSE(j.contains("violation"));
  EXPECT_EQ(j["status"], to_string(SolveStatus::kNotConverged));
}

TEST(AppTable, ShowsEveryRowAndTheActiveMarkers) {
  const Scenario sc = default_scenario();
  std::ostringstream os;
  print_strategy_table(os, "leader", sc.track, leader_windows(sc, sc.times), hand_built_optimal());
  const std::string text = os.str();
  EXPECT_NE(text.find("leader"), std::string::npos);
  EXPECT_NE(text.find("4334.387"), std::string::npos);
  EXPECT_NE(text.find("*L"), std::string::npos);
  EXPECT_NE(text.find("144.000"), std::string::npos);
  EXPECT_NE(text.find("882.00"), std::string::npos);
  EXPECT_NE(text.find("-0.5"), std::string::npos);

  Strategy bad;
  bad.status = SolveStatus::kInfeasible;
  bad.message = "cannot pass x_2 by 3600 s";
  bad.violation = {2, BoundKind::kLatest, 12.0};
  std::ostringstream os2;
  print_strategy_table(os2, "leader", sc.track, leader_windows(sc, sc.times), bad);
  EXPECT_NE(os2.str().find("NOT SOLVED"), std::string::npos);
  EXPECT_NE(os2.str().find(bad.message), std::string::npos);
  EXPECT_NE(os2.str().find("signal 2"), std::string::npos);
}

TEST(AppProfileCsv, SamplesEachPhaseAndEndsAtThePhaseEnds) {
  const Train train;
  const PhaseIntegrals integrals(train);
  const ArcIntegrals up = integrals.power(0.0, 20.0);
  const ArcIntegrals down = integrals.coast(20.0, 15.0);
  const ArcIntegrals stop = integrals.brake(15.0, 0.0);
  Strategy s;
  s.status = SolveStatus::kOptimal;
  double x = 0.0, t = 0.0;
  s.phases.push_back({PhaseKind::kPower, x, x + up.distance_m, 0.0, 20.0, t, t + up.time_s, 0});
  x += up.distance_m;
  t += up.time_s;
  s.phases.push_back({PhaseKind::kHold, x, x + 1000.0, 20.0, 20.0, t, t + 50.0, 0});
  x += 1000.0;
  t += 50.0;
  s.phases.push_back({PhaseKind::kCoast, x, x + down.distance_m, 20.0, 15.0, t, t + down.time_s, 0});
  x += down.distance_m;
  t += down.time_s;
  s.phases.push_back({PhaseKind::kBrake, x, x + stop.distance_m, 15.0, 0.0, t, t + stop.time_s, 0});

  std::ostringstream os;
  write_profile_csv_header(os);
  write_profile_csv_rows(os, "leader", train, s, 20);
  std::istringstream in(os.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "train,phase,kind,x_m,v_mps,t_s");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u) << line;
    rows.push_back(cells);
  }
  // 20 samples a phase; a phase's first sample is the previous phase's last.
  ASSERT_EQ(rows.size(), 1u + 4u * 19u);
  double last_x = -1.0, last_t = -1.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], "leader");
    const std::size_t k = i == 0 ? 0 : (i - 1) / 19;
    EXPECT_EQ(rows[i][1], std::to_string(k));
    EXPECT_EQ(rows[i][2], to_string(s.phases[k].kind));
    const double xi = std::stod(rows[i][3]), vi = std::stod(rows[i][4]), ti = std::stod(rows[i][5]);
    EXPECT_GE(xi, last_x - 1e-6);
    EXPECT_GE(ti, last_t - 1e-6);
    last_x = xi;
    last_t = ti;
    if (i == 0) {
      EXPECT_CLOSE(xi, s.phases[0].x_start_m, 1e-9, 1e-9);
      EXPECT_CLOSE(vi, s.phases[0].v_start_mps, 1e-9, 1e-9);
      EXPECT_CLOSE(ti, s.phases[0].t_start_s, 1e-9, 1e-9);
    }
    if (i > 0 && (i - 1) % 19 == 18) {
      // Exactly the phase's end, as printed with 12 digits.
      EXPECT_CLOSE(xi, s.phases[k].x_end_m, 1e-11);
      EXPECT_CLOSE(vi, s.phases[k].v_end_mps, 1e-11, 1e-12);
      EXPECT_CLOSE(ti, s.phases[k].t_end_s, 1e-11);
    }
  }
}

TEST(AppSeparation, ListsTheSignalsWhereTheLeaderIsLate) {
  Track track{{0.0, 1000.0, 2000.0, 3000.0}};
  Strategy leader, follower;
  leader.status = follower.status = SolveStatus::kOptimal;
  leader.signal_times_s = {0, 100, 400, 500};
  follower.signal_times_s = {150, 300, 450, 600};
  // j=1: 100 <= 150 ok; j=2: 400 > 300 by 100; j=3: 500 <= 450? no, by 50.
  const SeparationReport r = check_separation(track, leader, follower);
  EXPECT_TRUE(r.checked);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.violations.size(), 2u);
  EXPECT_EQ(r.violations[0].signal, 2);
  EXPECT_EQ(r.violations[0].seconds, 100.0);
  EXPECT_EQ(r.violations[1].signal, 3);
  EXPECT_EQ(r.violations[1].seconds, 50.0);
  const nlohmann::json j = separation_to_json(r, "unconstrained");
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["violations"][0]["signal"], 2);

  follower.signal_times_s = {150, 400, 500, 600};
  EXPECT_TRUE(check_separation(track, leader, follower).ok);
  follower.signal_times_s = {99, 400, 500, 600};  // follower leaves before the leader clears x_1
  EXPECT_EQ(check_separation(track, leader, follower).violations.at(0).signal, 1);

  follower.status = SolveStatus::kInfeasible;
  const SeparationReport none = check_separation(track, leader, follower);
  EXPECT_FALSE(none.checked);
  EXPECT_TRUE(separation_to_json(none, "timetable")["ok"].is_null());
}

// ---------------------------------------------------------------------------------------------
// The solve command

TEST(AppRunSolve, BadScenarioFileIsExitCode2) {
  SolveArgs args;
  args.scenario_path = "/nonexistent.toml";
  std::ostringstream out, err;
  EXPECT_EQ(run_solve(args, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("ttsep: error: "), std::string::npos);
  EXPECT_NE(err.str().find("/nonexistent.toml"), std::string::npos);
}

TEST(AppRunSolve, BadFieldIsExitCode2AndNamed) {
  const std::string path = temp_path("bad.toml");
  write_file(path, replaced("power = 3.0", "power = -3"));
  SolveArgs args;
  args.scenario_path = path;
  std::ostringstream out, err;
  EXPECT_EQ(run_solve(args, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("leader.power = -3"), std::string::npos) << err.str();
  std::filesystem::remove(path);
}

TEST(AppRunSolve, BadTimesAreExitCode2) {
  for (const char* times : {"0,1200,x", "0,1200,3600", "0,1200,3600,3000,7200,8400"}) {
    SolveArgs args;
    args.times = times;
    std::ostringstream out, err;
    EXPECT_EQ(run_solve(args, out, err), kExitBadInput) << times;
    EXPECT_NE(err.str().find("--times"), std::string::npos) << err.str();
  }
}

TEST(AppRunSolve, UnwritableProfileIsExitCode2) {
  SolveArgs args;
  args.profile_csv = "/nonexistent/dir/profile.csv";
  std::ostringstream out, err;
  EXPECT_EQ(run_solve(args, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("profile.csv"), std::string::npos);
}

// End to end on the embedded seed. The solver may not be finished: then the exit code is 1 and
// no energy is printed; once it solves, the energies are the seed's reference values.
TEST(AppRunSolve, DefaultScenarioJson) {
  SolveArgs args;
  args.json = true;
  std::ostringstream out, err;
  const int rc = run_solve(args, out, err);
  ASSERT_TRUE(rc == kExitOk || rc == kExitNotSolved) << rc << " " << err.str();
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(out.str())) << out.str();
  for (const char* key : {"leader", "follower", "total_energy", "scenario", "separation"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["scenario"], "seed-example");
  EXPECT_EQ(j["separation"]["mode"], "timetable");
  const bool solved = j["leader"]["feasible"].get<bool>() && j["follower"]["feasible"].get<bool>();
  EXPECT_EQ(rc == kExitOk, solved);
  if (!solved) {
    EXPECT_TRUE(j["total_energy"].is_null());
    EXPECT_FALSE(err.str().empty());
    return;
  }
  EXPECT_CLOSE(j["leader"]["energy"].get<double>(), 4334.387, 0.0, 2e-3);
  EXPECT_CLOSE(j["follower"]["energy"].get<double>(), 5414.535, 0.0, 2e-3);
  EXPECT_CLOSE(j["total_energy"].get<double>(), 4334.387 + 5414.535, 0.0, 4e-3);
  EXPECT_TRUE(j["separation"]["ok"].get<bool>());
}

TEST(AppRunSolve, HumanOutputOfTheDefaultHasBothTables) {
  SolveArgs args;
  std::ostringstream out, err;
  const int rc = run_solve(args, out, err);
  ASSERT_TRUE(rc == kExitOk || rc == kExitNotSolved) << rc << " " << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("seed-example"), std::string::npos);
  EXPECT_NE(text.find("leader:"), std::string::npos);
  EXPECT_NE(text.find("follower:"), std::string::npos);
  EXPECT_NE(text.find("total energy"), std::string::npos);
}

// A leader pushed ahead of time at x_3 has more time for the last 12 km than running can use:
// the table says where it comes to rest and how long it waits, and the JSON has the wait phase.
TEST(AppRunSolve, TerminalWaitIsShownInTablesAndJson) {
  SolveArgs args;
  args.times = "0,1200,3838.466,4754.114,7200,8400";
  std::ostringstream out, err;
  ASSERT_EQ(run_solve(args, out, err), kExitOk) << err.str();
  const std::string text = out.str();
  const auto at = text.find("comes to rest at x_4 at ");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_NE(text.find("no final brake (coasts to rest)"), std::string::npos);
  double rest_s = 0.0, wait_s = 0.0;
  ASSERT_EQ(std::sscanf(text.c_str() + at, "comes to rest at x_4 at %lf s and waits %lf s", &rest_s,
                        &wait_s), 2);
  EXPECT_NEAR(rest_s + wait_s, 7200.0, 0.011);  // both printed to 0.01 s
  EXPECT_GT(wait_s, 1.0);

  args.json = true;
  std::ostringstream jout, jerr;
  ASSERT_EQ(run_solve(args, jout, jerr), kExitOk) << jerr.str();
  const auto j = nlohmann::json::parse(jout.str());
  const auto& last = j["leader"]["phases"].back();
  EXPECT_EQ(last["kind"], "wait");
  EXPECT_CLOSE(last["t_end"].get<double>() - last["t_start"].get<double>(), wait_s, 0.0, 0.006);
}

// A leader held to its latest time 400 m before x_4 cannot coast to rest in those 400 m: it
// brakes into x_4 and waits there. Its table must name that final brake (the strategy's
// brake_speed_mps is 0 for a run that ends waiting), with the speed whose braking distance,
// integrated here independently (Simpson on dx = v dv / (Q + r(v))), is the distance it brakes.
TEST(AppRunSolve, TerminalWaitAfterBrakingAllTheWayNamesTheFinalBrake) {
  const std::string path = temp_path("brake-all-the-way.toml");
  std::string text = replaced("132000.0", "143600.0");
  const std::string times = "s = [0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0]";
  text.replace(text.find(times), times.size(), "s = [0.0, 1200.0, 3600.0, 5200.0, 7200.0, 8400.0]");
  write_file(path, text);
  SolveArgs args;
  args.scenario_path = path;
  std::ostringstream out, err;
  ASSERT_EQ(run_solve(args, out, err), kExitOk) << err.str();
  const std::string table = out.str();
  ASSERT_NE(table.find("comes to rest at x_4"), std::string::npos) << table;
  const auto at = table.find("leader: optimal");
  ASSERT_NE(at, std::string::npos) << table;
  const auto brake_at = table.find("final brake from ", at);
  ASSERT_NE(brake_at, std::string::npos) << table.substr(at, 200);
  ASSERT_LT(brake_at, table.find('\n', at));
  double v_brake = 0.0;
  ASSERT_EQ(std::sscanf(table.c_str() + brake_at, "final brake from %lf m/s", &v_brake), 1);

  args.json = true;
  std::ostringstream jout, jerr;
  ASSERT_EQ(run_solve(args, jout, jerr), kExitOk) << jerr.str();
  const auto j = nlohmann::json::parse(jout.str());
  double x_brake = -1.0;
  for (const auto& ph : j["leader"]["phases"]) {
    if (ph["kind"] == "brake" && x_brake < 0.0) x_brake = ph["x_start"].get<double>();
    if (ph["kind"] != "brake" && ph["kind"] != "wait") x_brake = -1.0;
  }
  ASSERT_GT(x_brake, 0.0);
  EXPECT_LT(x_brake, 143600.0);  // it brakes through x_3 into x_4
  const int n = 2000;
  const auto dx_dv = [](double v) { return v / (0.3 + 6.75e-3 + 5e-5 * v * v); };
  double distance_m = dx_dv(0.0) + dx_dv(v_brake);
  for (int i = 1; i < n; ++i) distance_m += (i % 2 ? 4.0 : 2.0) * dx_dv(v_brake * i / n);
  distance_m *= v_brake / n / 3.0;
  EXPECT_CLOSE(distance_m, 144000.0 - x_brake, 0.0, 0.05);  // the speed is printed to 1e-4 m/s
  std::filesystem::remove(path);
}

TEST(AppRunSolve, WithoutTimesSolvesUnconstrainedAndChecksSeparation) {
  const std::string path = temp_path("free.toml");
  write_file(path, kSeed.substr(0, kSeed.find("[times]")));
  SolveArgs args;
  args.scenario_path = path;
  args.json = true;
  const std::string csv = temp_path("free.csv");
  args.profile_csv = csv;
  std::ostringstream out, err;
  const int rc = run_solve(args, out, err);
  ASSERT_TRUE(rc == kExitOk || rc == kExitNotSolved) << rc << " " << err.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["separation"]["mode"], "unconstrained");
  EXPECT_TRUE(j["times"].is_null());
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "train,phase,kind,x_m,v_mps,t_s");
  std::filesystem::remove(path);
  std::filesystem::remove(csv);
}

// ttsep optimize on the seed with several starts: the human output names the start that won,
// the one with the lowest energy among the starts the JSON lists.
TEST(AppRunOptimize, MultiStartHumanOutputNamesTheWinningStart) {
  OptimizeArgs args;
  args.starts = 4;
  args.threads = 2;
  args.no_lcm = true;
  args.quiet = true;
  args.json = true;
  std::ostringstream jout, jerr;
  ASSERT_EQ(run_optimize(args, jout, jerr), kExitOk) << jerr.str();
  const nlohmann::json j = nlohmann::json::parse(jout.str());
  ASSERT_EQ(j["starts"].size(), 4u);
  int winner = -1;
  double lowest = 0.0;
  for (const nlohmann::json& s : j["starts"]) {
    if (!s["feasible"].get<bool>()) continue;
    const double e = s["total_energy"].get<double>();
    if (winner < 0 || e < lowest) {
      winner = s["start"].get<int>();
      lowest = e;
    }
  }
  ASSERT_GE(winner, 0);
  EXPECT_EQ(j["best_start"].get<int>(), winner);

  args.json = false;
  std::ostringstream out, err;
  ASSERT_EQ(run_optimize(args, out, err), kExitOk) << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("best start: " + std::to_string(winner) + " of 4 (starts 0..3)"), std::string::npos) << text;
  char row[96];
  std::snprintf(row, sizeof row, "  %5d  yes       %.9f", winner, lowest);
  const std::size_t at = text.find(row);
  ASSERT_NE(at, std::string::npos) << row << "\n" << text;
  EXPECT_NE(text.substr(at, text.find('\n', at) - at).find("<- best"), std::string::npos);
  EXPECT_EQ(text.find("<- best"), text.rfind("<- best")) << text;  // one winner
}

// ttsep optimize on a fleet of three seed trains: the JSON per train and per pair against the
// problem evaluated independently at the reported times, and the human tables per pair.
TEST(AppRunOptimize, FleetOutputPerTrainAndPair) {
  std::string toml = "name = \"fleet3\"\n[track]\nsignals = [0.0, 20000.0, 84000.0, 132000.0, 144000.0]\n";
  const char* names[] = {"A", "B", "C"};
  for (int i = 0; i < 3; ++i) {
    toml += std::string("[[train]]\nname = \"") + names[i] +
            "\"\npower = 3.0\nbrake = 0.3\nresistance = [6.75e-3, 0.0, 5e-5]\njourney_time = 7200.0\n";
    if (i > 0) toml += "depart = " + std::to_string(1200 * i) + "\n";
  }
  const std::string path = temp_path("fleet3.toml");
  write_file(path, toml);
  OptimizeArgs args;
  args.scenario_path = path;
  args.no_lcm = true;
  args.quiet = true;
  args.json = true;
  std::ostringstream jout, jerr;
  ASSERT_EQ(run_optimize(args, jout, jerr), kExitOk) << jerr.str();
  const nlohmann::json j = nlohmann::json::parse(jout.str());
  EXPECT_TRUE(j["s"].is_null());  // the two-train key: a fleet has pairs
  ASSERT_EQ(j["trains"].size(), 3u);
  ASSERT_EQ(j["pairs"].size(), 2u);
  EXPECT_EQ(j["pairs"][1]["leading"], "B");
  EXPECT_EQ(j["pairs"][1]["following"], "C");
  // Re-evaluate the reported times: energies per train and dJ/ds per free time agree.
  const outer::SeparationProblem problem(fleet_of(parse_scenario(toml, "fleet3")));
  std::vector<std::vector<double>> pairs;
  for (const nlohmann::json& p : j["pairs"]) pairs.push_back(p["s"].get<std::vector<double>>());
  const outer::SeparationEvaluation e = problem.evaluate_full(problem.timetable().join_pairs(pairs));
  ASSERT_TRUE(e.feasible) << e.message;
  // The search's energies come from warm-started solves, this one is cold: the inner solver
  // promises warm = cold to 1e-11 relative (SingleTrainSolver.WarmStartGivesTheColdAnswer).
  constexpr double kWarmColdRel = 1e-11;
  EXPECT_CLOSE(j["total_energy"].get<double>(), e.total_energy, kWarmColdRel);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(j["trains"][i]["name"], names[i]);
    EXPECT_CLOSE(j["trains"][i]["energy"].get<double>(), e.trains[static_cast<std::size_t>(i)].energy, kWarmColdRel);
    EXPECT_CLOSE(j["trains"][i]["strategy"]["energy"].get<double>(), e.trains[static_cast<std::size_t>(i)].energy, kWarmColdRel);
    sum += j["trains"][i]["energy"].get<double>();
  }
  EXPECT_CLOSE(sum, j["total_energy"].get<double>(), 1e-12);
  for (int p = 0; p < 2; ++p) {
    ASSERT_EQ(j["pairs"][p]["gradient"].size(), 2u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(j["pairs"][p]["free_signals"][k].get<int>(), k + 2);
      EXPECT_CLOSE(j["pairs"][p]["gradient"][k].get<double>(),
                   e.gradient[static_cast<std::size_t>(problem.timetable().free_index(p, k + 2))], 1e-9, 1e-9);
    }
  }
  args.json = false;
  std::ostringstream out, err;
  ASSERT_EQ(run_optimize(args, out, err), kExitOk) << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("pair 1: 'B' ahead of 'C'"), std::string::npos) << text;
  EXPECT_NE(text.find("B passes x_2 by / C passes x_1 from"), std::string::npos) << text;
  char total[96];
  std::snprintf(total, sizeof total, "total energy: %.9f J/kg (A %.6f, B %.6f, C %.6f)", j["total_energy"].get<double>(),
                e.trains[0].energy, e.trains[1].energy, e.trains[2].energy);
  EXPECT_NE(text.find(total), std::string::npos) << total << "\n" << text;
  // ttsep solve on the fleet: each train alone (no [times]), per train in the JSON.
  SolveArgs sargs;
  sargs.scenario_path = path;
  sargs.json = true;
  std::ostringstream sout, serr;
  ASSERT_EQ(run_solve(sargs, sout, serr), kExitOk) << serr.str();
  const nlohmann::json sj = nlohmann::json::parse(sout.str());
  ASSERT_EQ(sj["trains"].size(), 3u);
  EXPECT_CLOSE(sj["total_energy"].get<double>(), problem.alone_energy(), 1e-12);
  std::filesystem::remove(path);
}

TEST(AppRunOptimize, ProgressGoesToStderrUnlessQuiet) {
  OptimizeArgs args;
  args.no_lcm = true;
  args.json = true;
  args.tty = false;
  args.progress_after_s = 0.0;  // every run is "long"
  std::ostringstream out, err;
  ASSERT_EQ(run_optimize(args, out, err), kExitOk) << err.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  const std::string log = err.str();
  ASSERT_FALSE(log.empty());
  // The first line at the first evaluation, the last with the final numbers.
  EXPECT_EQ(log.rfind("ttsep optimize: 1 evaluations, ", 0), 0u) << log;
  const std::string last = log.substr(log.rfind('\n', log.size() - 2) + 1);
  char expected[128];
  std::snprintf(expected, sizeof expected, "ttsep optimize: %lld evaluations, best J = %.6f J/kg (",
                j["evaluations"].get<long long>(), j["total_energy"].get<double>());
  EXPECT_EQ(last.rfind(expected, 0), 0u) << last;
  // The gap to the both-trains-alone bound, from the JSON's own numbers.
  const double gap = j["total_energy"].get<double>() - j["unconstrained_energy"].get<double>();
  std::snprintf(expected, sizeof expected, "(%+.6f J/kg, %+.4f %% over the trains alone)", gap,
                100.0 * gap / j["unconstrained_energy"].get<double>());
  EXPECT_NE(last.find(expected), std::string::npos) << last << expected;
  EXPECT_NE(last.find(", done\n"), std::string::npos) << last;

  args.quiet = true;
  std::ostringstream qout, qerr;
  ASSERT_EQ(run_optimize(args, qout, qerr), kExitOk);
  EXPECT_EQ(qerr.str(), "");

  args.quiet = false;
  args.progress_after_s = -1.0;
  std::ostringstream bout, berr;
  EXPECT_EQ(run_optimize(args, bout, berr), kExitBadInput);
  EXPECT_NE(berr.str().find("--progress-after = -1: must be finite and >= 0"), std::string::npos) << berr.str();
}

// ---------------------------------------------------------------------------------------------
// Hostile input (issue 11): nesting, files that are not regular files, numbers out of range,
// the supported ranges

TEST(AppHostileInput, DeepKeysAreRefusedBeforeTheParserRecurses) {
  // 40,000 parts crashed toml++'s recursive descent with SIGSEGV.
  const std::string parts = [] {
    std::string k;
    for (int i = 0; i < 40000; ++i) k += ".k";
    return k;
  }();
  // Depths count from the root: the key sits in [times], the array's values below its key.
  expect_error(kSeed + "x" + parts + " = 1\n", {"case.toml:17: ", "nest 40002 levels", "at most 64"});
  expect_error("[t" + parts + "]\n" + kSeed, {"case.toml:2: ", "nest 40002 levels"});
  expect_error(kSeed + "deep = " + std::string(300, '[') + std::string(300, ']') + "\n", {"nest 302 levels"});
  expect_error(replaced("name", "# a comment with dots..." + parts + "\n\"a" + parts + "\" = 1\nname"),
               {"unknown key"});  // dots in comments and quoted keys are not parts
}

TEST(AppHostileInput, NestingDepthCountsKeyPartsTablesAndContainers) {
  EXPECT_EQ(toml_nesting("a = 1\n").depth, 1);
  EXPECT_EQ(toml_nesting("a.b.c = 1.5e3\n").depth, 3);
  EXPECT_EQ(toml_nesting("[t.u]\nv.w = [[1.5], {x.y = 2}]\n").depth, 2 + 2 + 1 + 1 + 2);
  EXPECT_EQ(toml_nesting("a = {b.c = {d.e = [1, [2]]}}\n").depth, 1 + 1 + 2 + 1 + 2 + 1 + 1);
  EXPECT_EQ(toml_nesting("\"a.b.c\" = 'd.e.f'\n").depth, 1);
  EXPECT_EQ(toml_nesting("a = \"\"\"x.\ny.z\"\"\"\nb.c.d.e = 1\n").line, 3);
  EXPECT_LE(toml_nesting(kSeed).depth, 3);
}

TEST(AppHostileInput, OnlyRegularFilesAreRead) {
  // A directory gave an internal error (exit 3), /dev/zero was read forever.
  for (const std::string& path : {std::string("/tmp"), std::string("/dev/zero"), std::string(".")}) {
    try {
      (void)load_scenario(path);
      ADD_FAILURE() << path << ": no error";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + path + "' is a "), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)load_scenario(""), ScenarioError);
  EXPECT_THROW((void)load_scenario("/proc/self/mem"), ScenarioError);  // a read error (EIO)
  const std::string big = temp_path("big.toml");
  write_file(big, kSeed + std::string(kMaxInputFileBytes, '#'));
  try {
    (void)load_scenario(big);
    ADD_FAILURE() << "no error for a file over the limit";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 16 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(big);
}

TEST(AppHostileInput, NumberOutsideTheDoubleRangeNamesTheKey) {
  expect_error(replaced("power = 3.0", "power = 1e400", "[follower]"),
               {"case.toml:10:", "in the value of 'follower.power'"});
  expect_error(replaced("132000.0", "\n  1e400"), {"in the value of 'track.signals'"});
  expect_error(replaced("depart = 1200.0", "depart = 9223372036854775808"), {"'follower.depart'"});
}

TEST(AppHostileInput, ValuesOutsideTheSupportedRangesNameKeyValueAndRange) {
  expect_error(replaced("power = 3.0", "power = 1e300"), {"leader.power = 1e+300", "[0.1, 100] W/kg"});
  expect_error(replaced("brake = 0.3", "brake = 1e-9"), {"leader.brake = 1e-09", "[0.01, 10]"});
  expect_error(replaced("[6.75e-3, 0.0, 5e-5]", "[0, 0.0, 5e-5]"), {"leader.resistance[0] = 0", "[1e-05, 0.1]"});
  expect_error(replaced("[6.75e-3, 0.0, 5e-5]", "[6.75e-3, 1e-9, 5e-5]"), {"resistance[1] = 1e-09", "(or 0)"});
  expect_error(replaced("20000.0", "1.0"), {"track.signals[1] = 1", "section 1 is 1 m long", "[10, 1e+05] m"});
  expect_error(replaced("144000.0", "300000.0"), {"section 4 is 168000 m long"});
  // depart + journey_time rounded back to depart, and the solver reported invalid_input (exit 1).
  expect_error(replaced("depart = 1200.0", "depart = 1e308"), {"follower.depart = 1e+308", "[0, 1e+06] s"});
  expect_error(replaced("depart = 1200.0", "depart = 9223372036854775807"), {"follower.depart = 9223372036854775808"});
  expect_error(replaced("journey_time = 7200.0", "journey_time = 2e6"), {"leader.journey_time = 2e+06"});
}

TEST(AppHostileInput, JourneyTimeJustAboveTheFastestRunIsRefusedUnlessSolved) {
  // A leader with 2 W/kg and r2 = 2e-4 on the seed's line: 1e-6 above its fastest run the single
  // journey ended not_converged (exit 1); the seed's own leader is solved there.
  const std::string weak = replaced("resistance = [6.75e-3, 0.0, 5e-5]", "resistance = [6.75e-3, 0.0, 2e-4]",
                                    "[leader]");
  const auto with_journey = [](std::string text, double factor) {
    text = text.substr(0, text.find("[times]"));
    const Scenario sc = parse_scenario(text, "base");
    const double fastest_s = fastest_run(PhaseIntegrals(sc.leader), sc.track).journey_time_s();
    return std::pair{text.replace(text.find("journey_time = 7200.0"), 21,
                                  "journey_time = " + format_number(fastest_s * factor)),
                     fastest_s};
  };
  std::string slow = weak;
  slow.replace(slow.find("power = 3.0"), 11, "power = 2.0");
  const auto [close_text, fastest_s] = with_journey(slow, 1.0 + 1e-6);
  expect_error(close_text, {"leader.journey_time = ",
                            "too close to the train's fastest run (" + format_number(fastest_s) + " s)",
                            ">= " + format_number(fastest_s * 1.01) + " s (1 % above it); this one is not solved"});
  const SingleTrainSolver solver;
  const Scenario solved = parse_scenario(with_journey(kSeed, 1.0 + 1e-6).first, "seed-close");
  EXPECT_EQ(solver.solve(solved.leader, solved.track, leader_windows(solved, std::nullopt)).status,
            SolveStatus::kOptimal);
  // Within 1 % a journey time the solver solves alone is accepted (this shipped line is 0.64 %
  // above its leader's fastest run).
  const Scenario line16 = load_scenario(TTSEP_SOURCE_DIR "/bench/scenarios/reference-line16.toml");
  EXPECT_LT(line16.leader_journey_s,
            1.01 * fastest_run(PhaseIntegrals(line16.leader), line16.track).journey_time_s());
  // Further away it is solved; below the fastest run it is parsed and reported infeasible.
  const Scenario ok = parse_scenario(with_journey(slow, 1.011).first, "ok");
  EXPECT_EQ(solver.solve(ok.leader, ok.track, leader_windows(ok, std::nullopt)).status, SolveStatus::kOptimal);
  const Scenario below = parse_scenario(with_journey(slow, 0.999).first, "below");
  EXPECT_EQ(solver.solve(below.leader, below.track, leader_windows(below, std::nullopt)).status,
            SolveStatus::kInfeasible);
}

}  // namespace
}  // namespace ttsep::app
