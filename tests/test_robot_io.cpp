#include <functional>

#include <gtest/gtest.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/sha256.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

TEST(RobotIo, BuiltinsCarryTheSpecificationTable) {
  Robot pro = io::load_robot("swhegpro");
  EXPECT_EQ(pro.name, "swhegpro");
  EXPECT_DOUBLE_EQ(pro.specs.total_mass_kg, 10.08);
  EXPECT_DOUBLE_EQ(pro.specs.rim_radius_mm, 100.0);
  EXPECT_DOUBLE_EQ(pro.specs.max_radius_mm, 130.0);
  EXPECT_EQ(pro.specs.drive_motor_count, 6);
  EXPECT_EQ(pro.specs.push_rod_count, 12);
  EXPECT_DOUBLE_EQ(pro.drive.reduction_ratio, 39.0);
  EXPECT_DOUBLE_EQ(pro.drive.push_rod_force_n, 60.0);
  ASSERT_TRUE(pro.pro.has_value());
  EXPECT_DOUBLE_EQ(pro.pro->centre_rod_mm, 55.0);
  EXPECT_DOUBLE_EQ(pro.pro->rod_base_x_mm, 98.4);
  EXPECT_DOUBLE_EQ(pro.pro->rod_base_y_mm, -21.5);

  Robot p3 = io::load_robot("swhegpro3");
  EXPECT_DOUBLE_EQ(p3.specs.hip_to_hip_mm, 510.0);
  EXPECT_DOUBLE_EQ(p3.specs.max_radius_mm, 220.0);
  EXPECT_DOUBLE_EQ(p3.specs.total_mass_kg, 17.65);
  ASSERT_TRUE(p3.pro3.has_value());
  EXPECT_NEAR(p3.pro3->theta1_rad, deg_to_rad(92.72), 1e-15);
  EXPECT_DOUBLE_EQ(p3.pro3->L_arc_mm, 240.0);
  EXPECT_DOUBLE_EQ(p3.pro3->rod_base_length_mm, 105.0);
  EXPECT_DOUBLE_EQ(p3.pro3->stroke_max_mm, 50.0);
  EXPECT_EQ(p3.pro3->spoke_count, 3);
  EXPECT_EQ(p3.sha256, io::sha256_hex(*builtin_file("data/robots/swhegpro3.json")));
}

TEST(RobotIo, JsonRoundTrip) {
  for (const auto& name : io::builtin_robot_names()) {
    Robot a = io::load_robot(name);
    nlohmann::json j = io::robot_to_json(a);
    Robot b = io::parse_robot(j, name + "-roundtrip.json");
    EXPECT_EQ(io::robot_to_json(b), j) << name;
  }
}

TEST(RobotIo, UnknownNameNamesTheFlag) {
  try {
    io::load_robot("no-such-robot");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--robot"), std::string::npos);
  }
}

namespace {
/// parse_robot rejects `doc` with an InputError whose message holds `fragment`.
void expect_error(const nlohmann::json& doc, const std::string& fragment) {
  try {
    io::parse_robot(doc, "r.json");
    ADD_FAILURE() << "no error for " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(RobotIo, ValidationNamesPaths) {
  auto base = io::robot_to_json(io::load_robot("swhegpro3"));
  auto d = base; d["wheel_linkage"]["r2_mm"] = -1;
  expect_error(d, "r.json: /wheel_linkage/r2_mm: expected a positive number, got -1");
  d = base; d["wheel_linkage"]["stroke_max_mm"] = -5;
  expect_error(d, "/wheel_linkage/stroke_max_mm");
  d = base; d["wheel_linkage"]["stroke_max_mm"] = 0;
  expect_error(d, "/wheel_linkage/stroke_max_mm: expected a value above stroke_min_mm");
  d = base; d["specifications"]["max_radius_mm"] = 10;
  expect_error(d, "/specifications/max_radius_mm: expected a value >= rim_radius_mm");
  d = base; d["specifications"].erase("body_mass_kg");
  expect_error(d, "/specifications: missing required key \"body_mass_kg\"");
  d = base; d["extra"] = true;
  expect_error(d, "/extra: unknown key");
  d = base; d["schema"] = "wheelleg.robot/9";
  expect_error(d, "/schema: expected one of \"wheelleg.robot/1\"");
  d = base; d["drive_train"]["reduction_ratio"] = "39";
  expect_error(d, "/drive_train/reduction_ratio: expected a number, got \"39\"");
  d = base; d["dynamics"]["timestep_s"] = 0;
  expect_error(d, "r.json: /dynamics/timestep_s: expected a number in");
  d = base; d["dynamics"]["contact_time_constant_s"] = 0.001;
  expect_error(d, "/dynamics/contact_time_constant_s: expected a value >= 2 timestep_s");
  d = base; d["dynamics"].erase("velocity_gain_nm_s_per_rad");
  expect_error(d, "/dynamics: missing required key \"velocity_gain_nm_s_per_rad\"");
  d = base; d["dynamics"]["spoke_radius"] = 1;
  expect_error(d, "/dynamics/spoke_radius: unknown key");
}

TEST(RobotIo, DynamicsSectionIsOptionalAndTyped) {
  auto p3doc = nlohmann::json::parse(*builtin_file("data/robots/swhegpro3.json"));
  p3doc.erase("dynamics");
  EXPECT_FALSE(io::parse_robot(p3doc, "r.json").dynamics.has_value());
  const Robot p3 = io::load_robot("swhegpro3");
  ASSERT_TRUE(p3.dynamics.has_value());
  EXPECT_DOUBLE_EQ(p3.dynamics->timestep_s, 0.001);
  EXPECT_DOUBLE_EQ(p3.dynamics->velocity_gain_nm_s_per_rad, 20.0);
  EXPECT_DOUBLE_EQ(p3.dynamics->tip_over_pitch_limit_deg, 60.0);
  EXPECT_FALSE(p3.dynamics->rim_modules.has_value());
  // SWhegPro (issue 20): the module and terrain values of its MuJoCo model.
  const Robot pro = io::load_robot("swhegpro");
  ASSERT_TRUE(pro.dynamics && pro.dynamics->rim_modules && pro.dynamics->terrains);
  EXPECT_DOUBLE_EQ(pro.dynamics->rim_modules->rim_capsule_radius_mm, 5.0);
  EXPECT_NEAR(pro.dynamics->rim_modules->swheg_clock.theta_f_rad, deg_to_rad(30.0), 1e-15);
  EXPECT_DOUBLE_EQ(pro.dynamics->terrains->uneven.height_max_mm, 40.0);
  // Every value of either section, at any depth, is a labelled assumption with its reason.
  std::function<void(const nlohmann::json&, const std::string&)> labelled = [&](const nlohmann::json& v, const std::string& at) {
    if (v.contains("value")) {
      EXPECT_TRUE(v.contains("assumption") && v["assumption"].is_string() && !v["assumption"].get<std::string>().empty()) << at;
      return;
    }
    for (const auto& [key, c] : v.items()) {
      if (key == "description") continue;
      ASSERT_TRUE(c.is_object()) << at << "/" << key;
      labelled(c, at + "/" + key);
    }
  };
  for (const char* name : {"swhegpro3", "swhegpro"})
    labelled(nlohmann::json::parse(*builtin_file(std::string("data/robots/") + name + ".json"))["dynamics"], name);
  // Which keys the section needs depends on the mechanism.
  auto prodoc = nlohmann::json::parse(*builtin_file("data/robots/swhegpro.json"));
  auto d = prodoc;
  d["dynamics"].erase("rim_modules");
  expect_error(d, "/dynamics: missing required key \"rim_modules\"");
  d = prodoc;
  d["dynamics"]["terrains"]["grass"]["contact_time_constant_s"] = 0.001;
  expect_error(d, "/dynamics/terrains/grass/contact_time_constant_s: expected a value >= 2 timestep_s");
  d = prodoc;
  d["dynamics"]["rim_modules"]["leg_clock"]["swheg"]["theta_f_deg"] = 200;
  expect_error(d, "/dynamics/rim_modules/leg_clock/swheg/theta_f_deg: expected");
  d = prodoc;
  d["dynamics"]["terrains"]["pebbles"]["cell_mm"] = 5;
  expect_error(d, "/dynamics/terrains/pebbles/cell_mm: expected a cell size leaving at most 20000 cells");
  auto p3full = nlohmann::json::parse(*builtin_file("data/robots/swhegpro3.json"));
  p3full["dynamics"].erase("spoke_capsule_radius_mm");
  expect_error(p3full, "/dynamics: missing required key \"spoke_capsule_radius_mm\"");
}

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(io::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(io::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(io::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}
