// `ttsep import ttobench` (app/import_command.cpp): TTOBench units, the r2 caveat, legs between
// stops, signals, journey times, and the round trip import -> scenario file -> Track/Train. The
// data are the project's copy, data/ttobench/.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/import_command.hpp"
#include "app/scenario.hpp"
#include "app/train_input.hpp"
#include "expect_close.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"

namespace ttsep::app {
namespace {

const std::string kData = std::string(TTSEP_SOURCE_DIR) + "/data/ttobench/";
std::string track_file(const std::string& id) { return kData + "tracks/" + id + ".json"; }
std::string train_file(const std::string& id) { return kData + "trains/" + id + ".json"; }

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ttsep_test_import_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

ImportArgs args_for(const std::string& track, const std::string& train) {
  ImportArgs a;
  a.track_path = track_file(track);
  a.train_path = train_file(train);
  a.block_length_m = 2000.0;
  a.journey_factor = 1.2;
  a.out_path = "imported.toml";
  return a;
}

// `f` throws a ScenarioError whose message contains every one of `parts`.
template <class F>
void expect_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    for (const std::string& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
  }
}

// TTOBench's own Sauthoff evaluation (utils/rolling_resistance.py): specific resistance in N/kN
// at v km/h, times the weight in kN, in kN.
double sauthoff_kn(double v_kmh, double mass_kg, double coaches) {
  const double weight_kn = mass_kg * 9.81 * 1e-3;
  const double srr = 1.9 + 0.0025 * v_kmh + 4.8 * ((coaches + 2.7) / weight_kn) * 0.0145 * (v_kmh + 15.0) * (v_kmh + 15.0);
  return srr * weight_kn * 1e-3;
}

// The Davis resistance of a model train in kN at v km/h.
double davis_kn(const Train& t, double v_kmh) {
  const double v = v_kmh / 3.6;
  return t.resistance(v) * t.mass_kg * (1.0 + t.rotating_mass_factor) * 1e-3;
}

TEST(ImportTtobench, TrainUnitsPerUnitEffectiveMass) {
  // FLIRT: 122 t, rho 10 %, 2600 kW, 200 kN, 160 km/h, max deceleration 1.1 m/s^2; Davis in kN,
  // kN/(km/h), kN/(km/h)^2, r2 halved (below).
  const TtobenchTrain flirt = read_ttobench_train(train_file("CH_Stadler_FLIRT_TPF"), R2Rule::kAuto);
  const Train t = to_model_train(flirt.input, "leader");
  const double m_eff = 122000.0 * 1.1;
  EXPECT_EQ(flirt.id, "CH_Stadler_FLIRT_TPF");
  EXPECT_EQ(t.mass_kg, 122000.0);
  EXPECT_CLOSE(t.rotating_mass_factor, 0.10, 1e-15);
  EXPECT_CLOSE(t.power_w_per_kg, 2600e3 / m_eff, 1e-15);
  EXPECT_CLOSE(t.force_limit_mps2, 200e3 / m_eff, 1e-15);
  EXPECT_CLOSE(t.max_speed_mps, 160.0 / 3.6, 1e-15);
  EXPECT_EQ(t.brake_mps2, 1.1);  // the comfort limit binds before (200 + 1220) kN / m_eff
  EXPECT_CLOSE(t.r0_mps2, 2378.88 / m_eff, 1e-15);
  EXPECT_CLOSE(t.r1_per_s, 0.01698165 * 1000.0 * 3.6 / m_eff, 1e-15);
  EXPECT_CLOSE(t.r2_per_m, 0.00093264 / 2.0 * 1000.0 * 3.6 * 3.6 / m_eff, 1e-15);

  // Beijing subway: no deceleration limit, so the brake is the braking force (260 kN reg, 0 pn).
  const Train b = to_model_train(read_ttobench_train(train_file("CN_Beijing_Subway"), R2Rule::kAuto).input, "leader");
  EXPECT_CLOSE(b.brake_mps2, 260e3 / 278000.0, 1e-15);
  EXPECT_EQ(b.rotating_mass_factor, 0.0);
  EXPECT_EQ(b.r1_per_s, 0.0);

  // The same train written in N, m/s, t and N/(m/s): the same model train.
  std::ifstream in(train_file("CN_Beijing_Subway"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["mass"] = {{"unit", "t"}, {"value", 278}};
  j["max traction force"] = {{"unit", "N"}, {"value", 310000.0}};
  j["max speed"] = {{"unit", "m/s"}, {"value", 80.0 / 3.6}};
  j["rolling resistance r2"] = {{"unit", "N/(m/s)^2"}, {"value", 0.0022294 * 12960.0}};
  const std::string text = j.dump();
  const Train si = to_model_train(read_ttobench_train(write_temp("si.json", text), R2Rule::kAuto).input, "leader");
  EXPECT_CLOSE(si.force_limit_mps2, b.force_limit_mps2, 1e-15);
  EXPECT_CLOSE(si.max_speed_mps, b.max_speed_mps, 1e-15);
  EXPECT_CLOSE(si.r2_per_m, b.r2_per_m, 1e-14);
  EXPECT_EQ(si.mass_kg, b.mass_kg);
}

TEST(ImportTtobench, R2OfFlirtAndKissIsTheSauthoffSecondDerivative) {
  for (const auto& [id, coaches, mass] : {std::tuple{"CH_Stadler_FLIRT_TPF", 4.0, 122000.0},
                                          std::tuple{"CH_Stadler_KISS_SBB", 6.0, 297000.0}}) {
    const TtobenchTrain auto_rule = read_ttobench_train(train_file(id), R2Rule::kAuto);
    EXPECT_TRUE(auto_rule.r2_halved) << id << ": " << auto_rule.r2_note;
    const Train halved = to_model_train(auto_rule.input, "t");
    const Train given = to_model_train(read_ttobench_train(train_file(id), R2Rule::kAsGiven).input, "t");
    EXPECT_CLOSE(given.r2_per_m, 2.0 * halved.r2_per_m, 1e-15);
    // Halved, the Davis polynomial is the Sauthoff formula at every speed (to the data's 6 or 7
    // digits); as given it is not (at 160 km/h 70 % too much for FLIRT, 61 % for KISS).
    for (double v : {0.0, 40.0, 80.0, 120.0, 160.0}) {
      EXPECT_CLOSE(davis_kn(halved, v), sauthoff_kn(v, mass, coaches), 2e-6) << id << " at " << v << " km/h";
    }
    EXPECT_GT(davis_kn(given, 160.0), 1.15 * sauthoff_kn(160.0, mass, coaches)) << id;
  }
  // VIRM6 gives no coach count: its r2 is taken as given, unless --r2 halve.
  const TtobenchTrain virm = read_ttobench_train(train_file("NL_Intercity_VIRM6"), R2Rule::kAuto);
  EXPECT_FALSE(virm.r2_halved);
  EXPECT_EQ((*virm.input.davis_n)[2], 0.001 * 12960.0);
  EXPECT_EQ((*read_ttobench_train(train_file("NL_Intercity_VIRM6"), R2Rule::kHalve).input.davis_n)[2], 0.001 * 12960.0 / 2.0);
}

TEST(ImportTtobench, LegsBetweenStopsAreRebasedToZero) {
  const std::string track = write_temp("legs.json", R"({
    "metadata": {"id": "legs", "library version": "test"},
    "stops": {"unit": "m", "values": [0.0, 1200.0, 3000.0]},
    "speed limits": {"units": {"position": "m", "velocity": "km/h"}, "values": [[0.0, 80], [1200.0, 120]]},
    "gradients": {"units": {"position": "m", "slope": "permil"},
                  "values": [[0.0, 1.0], [500.0, 2.0], [1000.0, 3.0], [2500.0, 4.0]]}})");
  const TtobenchTrack t = read_ttobench_track(track);
  const Leg first = leg_of(t, 0, 1);
  EXPECT_EQ(first.length_m, 1200.0);
  EXPECT_EQ(first.gradients_permille, (std::vector<std::pair<double, double>>{{0, 1}, {500, 2}, {1000, 3}}));
  EXPECT_EQ(first.speed_limits_kmh, (std::vector<std::pair<double, double>>{{0, 80}}));
  // The row in force at 1200 m (3 per mille from 1000 m) starts the second leg at 0.
  const Leg second = leg_of(t, 1, 2);
  EXPECT_EQ(second.length_m, 1800.0);
  EXPECT_EQ(second.gradients_permille, (std::vector<std::pair<double, double>>{{0, 3}, {1300, 4}}));
  EXPECT_EQ(second.speed_limits_kmh, (std::vector<std::pair<double, double>>{{0, 120}}));
  const Leg whole = leg_of(t, 0, 2);
  EXPECT_EQ(whole.gradients_permille.size(), 4u);
  expect_error([&] { (void)leg_of(t, 1, 1); }, {"--to-stop = 1", "must be after --from-stop = 1"});
  expect_error([&] { (void)leg_of(t, 0, 3); }, {"--to-stop = 3", "stops 0..2"});
  expect_error([&] { (void)leg_of(t, -1, 2); }, {"--from-stop = -1"});

  // The reference line's middle leg, through the command: 5210 m, signals every <= 2000 m.
  ImportArgs a = args_for("00_reference", "NL_Intercity_VIRM6");
  a.from_stop = 1;
  a.to_stop = 2;
  a.journey_factor.reset();
  a.journey_time_s = 300.0;
  const Scenario sc = parse_scenario(import_ttobench(a), "leg");
  EXPECT_EQ(sc.track.signals_m, (std::vector<double>{0.0, 5210.0 / 3.0, 2.0 * 5210.0 / 3.0, 5210.0}));
  EXPECT_EQ(sc.track.gradients, (std::vector<GradientChange>{{0.0, 0.0}}));
  EXPECT_EQ(sc.track.speed_limits, (std::vector<SpeedLimitChange>{{0.0, 140.0 / 3.6}}));
  EXPECT_EQ(sc.leader_journey_s, 300.0);
  EXPECT_EQ(sc.follower_journey_s, 300.0);
}

TEST(ImportTtobench, RoundTripGivesTheSameTrackAndTrains) {
  for (const char* line : {"CH_StGallen_Wil", "CH_Fribourg_Bern", "SE_Vasteras_Kolback", "00_var_gradient_minusplus_6",
                           "00_var_speed_limit_100"}) {
    ImportArgs a = args_for(line, "CH_Stadler_KISS_SBB");
    a.follower_train_path = train_file("NL_Intercity_VIRM6");
    a.follower_depart_s = 240.0;
    a.follower_journey_factor = 1.3;
    const std::string text = import_ttobench(a);
    const Scenario sc = parse_scenario(text, line);
    // The track: every row of the data, positions and values exact; limits km/h / 3.6.
    const TtobenchTrack data = read_ttobench_track(track_file(line));
    ASSERT_EQ(sc.track.gradients.size(), data.gradients_permille.size()) << line;
    for (std::size_t i = 0; i < data.gradients_permille.size(); ++i) {
      EXPECT_EQ(sc.track.gradients[i].start_m, data.gradients_permille[i].first);
      EXPECT_EQ(sc.track.gradients[i].permille, data.gradients_permille[i].second);
    }
    ASSERT_EQ(sc.track.speed_limits.size(), data.speed_limits_kmh.size()) << line;
    for (std::size_t i = 0; i < data.speed_limits_kmh.size(); ++i) {
      EXPECT_EQ(sc.track.speed_limits[i].start_m, data.speed_limits_kmh[i].first);
      EXPECT_CLOSE(sc.track.speed_limits[i].limit_mps, data.speed_limits_kmh[i].second * 1000.0 / 3600.0, 1e-15);
    }
    EXPECT_EQ(sc.track.signals_m.front(), 0.0);
    EXPECT_EQ(sc.track.signals_m.back(), data.stops_m.back());
    for (std::size_t j = 1; j < sc.track.signals_m.size(); ++j) {
      EXPECT_LE(sc.track.signals_m[j] - sc.track.signals_m[j - 1], 2000.0 * (1.0 + 1e-12));
    }
    EXPECT_EQ(sc.n_sections(), static_cast<int>(std::ceil(data.stops_m.back() / 2000.0)));
    // The trains: what the import's own conversion gives, bit for bit.
    const Train kiss = to_model_train(read_ttobench_train(a.train_path, R2Rule::kAuto).input, "leader");
    const Train virm = to_model_train(read_ttobench_train(*a.follower_train_path, R2Rule::kAuto).input, "follower");
    EXPECT_EQ(sc.leader, kiss) << line;
    EXPECT_EQ(sc.follower, virm) << line;
    // Journey times: the factors times the fastest runs, exactly; the follower's departure.
    EXPECT_EQ(sc.leader_journey_s, 1.2 * fastest_journey_s(kiss, sc.track));
    EXPECT_EQ(sc.follower_journey_s, 1.3 * fastest_journey_s(virm, sc.track));
    EXPECT_EQ(sc.follower_depart_s, 240.0);
    // Parsing the written text again gives the same scenario (what a later `ttsep solve` reads).
    const Scenario again = parse_scenario(text, "again");
    EXPECT_EQ(again.track.gradients, sc.track.gradients);
    EXPECT_EQ(again.leader, sc.leader);
  }
}

TEST(ImportTtobench, SignalsFromTheCommandLine) {
  ImportArgs a = args_for("00_var_speed_limit_100", "NL_Intercity_VIRM6");
  a.block_length_m.reset();
  a.signals = "10000, 25000,40000";
  const Scenario sc = parse_scenario(import_ttobench(a), "s");
  EXPECT_EQ(sc.track.signals_m, (std::vector<double>{0, 10000, 25000, 40000, 48531}));
  a.signals = "10000,5000";
  expect_error([&] { (void)import_ttobench(a); }, {"--signals 5000", "increase strictly inside the leg (0, 48531)"});
  a.signals = "48531";
  expect_error([&] { (void)import_ttobench(a); }, {"--signals 48531"});
  a.signals = "1e4,x";
  expect_error([&] { (void)import_ttobench(a); }, {"--signals item 2 'x' is not a finite number"});
  a.block_length_m = 1000.0;
  expect_error([&] { (void)import_ttobench(a); }, {"--signals and --block-length both given"});
  a.signals.reset();
  a.block_length_m = -1.0;
  expect_error([&] { (void)import_ttobench(a); }, {"--block-length = -1", "> 0"});
  a.block_length_m.reset();
  expect_error([&] { (void)import_ttobench(a); }, {"give the signals: --signals"});
}

TEST(ImportTtobench, BadArgumentsAndDataNameTheFlagOrField) {
  ImportArgs a = args_for("CH_StGallen_Wil", "CH_Stadler_FLIRT_TPF");
  a.journey_time_s = 900.0;
  expect_error([&] { (void)import_ttobench(a); }, {"--journey-time and --journey-factor both given"});
  a.journey_factor.reset();
  a.journey_time_s.reset();
  expect_error([&] { (void)import_ttobench(a); }, {"give the leader's journey"});
  a.journey_factor = 0.9;
  expect_error([&] { (void)import_ttobench(a); }, {"--journey-factor = 0.9", "must be > 1"});
  a.journey_factor = 1.2;
  a.follower_journey_factor = std::nan("");
  expect_error([&] { (void)import_ttobench(a); }, {"--follower-journey-factor = nan"});
  a.follower_journey_factor.reset();
  a.journey_factor.reset();
  a.journey_time_s = -5.0;
  expect_error([&] { (void)import_ttobench(a); }, {"--journey-time = -5: must be finite and > 0"});
  a.journey_time_s = 900.0;  // FLIRT's fastest run on the line is 994 s
  expect_error([&] { (void)import_ttobench(a); },
               {"--journey-time = 900: below the leader's fastest run on the leg (" +
                format_number(fastest_journey_s(to_model_train(read_ttobench_train(a.train_path, R2Rule::kAuto).input, "t"),
                                                track_of(leg_of(read_ttobench_track(a.track_path), 0, 1), {0.0, 29556.1}))) +
                " s)"});
  a.journey_time_s = 1000.0;  // enough for FLIRT, not for VIRM6 (1038 s)
  a.follower_train_path = train_file("NL_Intercity_VIRM6");
  expect_error([&] { (void)import_ttobench(a); }, {"--journey-time = 1000 (also the follower's): below the follower's fastest run"});
  a.follower_train_path.reset();
  a.journey_time_s.reset();
  a.journey_factor = 1.2;
  a.follower_depart_s = -1.0;
  expect_error([&] { (void)import_ttobench(a); }, {"--follower-depart = -1: must be finite and >= 0"});
  a.follower_depart_s.reset();
  a.r2 = "double";
  expect_error([&] { (void)import_ttobench(a); }, {"--r2 = 'double'", "auto, as-given or halve"});
  a.r2 = "auto";
  a.format = "osm";
  expect_error([&] { (void)import_ttobench(a); }, {"unknown data set 'osm'"});
  a.format = "ttobench";
  a.track_path = "/nonexistent.json";
  expect_error([&] { (void)import_ttobench(a); }, {"track file '/nonexistent.json'"});
  // Broken data: the file, the field and the value or unit.
  a.track_path = write_temp("bad.json", "{\"metadata\": {\"id\": \"x\"}, \"stops\": {\"unit\": \"m\", \"values\": [0, 1000]},"
                                        " \"gradients\": {\"units\": {\"position\": \"m\", \"slope\": \"deg\"}, \"values\": [[0, 1]]}}");
  expect_error([&] { (void)import_ttobench(a); }, {"bad.json", "'gradients'.units.slope unit = \"deg\"", "permil"});
  a.track_path = write_temp("bad2.json", "{\"metadata\": {\"id\": \"x\"}, \"stops\": {\"unit\": \"m\", \"values\": [0, 1000]},"
                                         " \"speed limits\": {\"units\": {\"position\": \"m\", \"velocity\": \"km/h\"},"
                                         " \"values\": [[0, 80], [600, 90], [400, 100]]}}");
  expect_error([&] { (void)import_ttobench(a); }, {"'speed limits'.values[2] position = 400", "not greater"});
  a.track_path = write_temp("bad3.json", "{\"metadata\": {\"id\": \"x\"}, \"stops\": {\"unit\": \"m\", \"values\": [0, 1000]},"
                                         " \"speed limits\": {\"units\": {\"position\": \"m\", \"velocity\": \"km/h\"},"
                                         " \"values\": [[0, -80]]}}");
  expect_error([&] { (void)import_ttobench(a); }, {"'speed limits'.values[0] = -80 km/h: must be > 0"});
  a.track_path = write_temp("bad4.json", "{\"metadata\": {\"id\": \"x\"}, \"stops\": {\"unit\": \"m\", \"values\": [0, 1000]}");
  expect_error([&] { (void)import_ttobench(a); }, {"bad4.json: not valid JSON"});
  // A leg the train cannot climb: 100 per mille is beyond VIRM6's traction force.
  a.track_path = write_temp("steep.json", "{\"metadata\": {\"id\": \"steep\"}, \"stops\": {\"unit\": \"m\", \"values\": [0, 5000]},"
                                          " \"gradients\": {\"units\": {\"position\": \"m\", \"slope\": \"permil\"},"
                                          " \"values\": [[0, 0], [2000, 100]]}}");
  a.train_path = train_file("NL_Intercity_VIRM6");
  expect_error([&] { (void)import_ttobench(a); }, {"the leader (NL_Intercity_VIRM6) cannot run the leg (infeasible): "});
  a.track_path = track_file("CH_StGallen_Wil");
  a.train_path = write_temp("train.json", "{\"metadata\": {\"id\": \"x\"}, \"mass\": {\"unit\": \"kg\", \"value\": 1e5}}");
  expect_error([&] { (void)import_ttobench(a); }, {"train.json: missing field 'max traction power'"});
  // Data outside ttsep's supported ranges: the file, the train and the scenario key.
  std::ifstream in(train_file("NL_Intercity_VIRM6"));
  nlohmann::json weak = nlohmann::json::parse(in);
  weak["max traction power"]["value"] = 1.0;  // 1 kW for 391 t
  a.train_path = write_temp("weak.json", weak.dump());
  expect_error([&] { (void)import_ttobench(a); },
               {"weak.json (NL_Intercity_VIRM6 as the leader's scenario keys): leader.power_w = 1000 W is ",
                "outside the supported range [0.1, 100] W/kg"});
}

// --journey-factor multiplies the fastest run on the real line: on a limited line it can be no
// faster than running the whole line at the limits.
TEST(ImportTtobench, FastestRunOnALimitedLegRespectsTheLimit) {
  ImportArgs a = args_for("00_var_speed_limit_100", "NL_Intercity_VIRM6");
  const Scenario sc = parse_scenario(import_ttobench(a), "limited");
  double at_limits_s = 0.0;
  for (std::size_t i = 0; i < sc.track.speed_limits.size(); ++i) {
    const double end = i + 1 < sc.track.speed_limits.size() ? sc.track.speed_limits[i + 1].start_m : sc.track.length_m();
    at_limits_s += (end - sc.track.speed_limits[i].start_m) / sc.track.speed_limits[i].limit_mps;
  }
  EXPECT_GT(fastest_journey_s(sc.leader, sc.track), at_limits_s);
}

TEST(ImportTtobench, RunImportWritesTheFileAndSaysWhat) {
  ImportArgs a = args_for("SE_Vasteras_Kolback", "CH_Stadler_FLIRT_TPF");
  a.out_path = temp_path("out.toml");
  a.command_line = "ttsep import ttobench ...";
  std::ostringstream out, err;
  EXPECT_EQ(run_import(a, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("wrote " + a.out_path + ": 'SE_Vasteras_Kolback-CH_Stadler_FLIRT_TPF', 19305.4 m, 10 sections, "
                           "46 gradient rows, 6 speed-limit rows"),
            std::string::npos)
      << out.str();
  const Scenario sc = load_scenario(a.out_path);
  EXPECT_EQ(sc.n_sections(), 10);
  a.out_path = "/proc/ttsep_cannot_write.toml";
  std::ostringstream out2, err2;
  EXPECT_EQ(run_import(a, out2, err2), 2);
  EXPECT_NE(err2.str().find("--out = '/proc/ttsep_cannot_write.toml': cannot be written"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace ttsep::app
