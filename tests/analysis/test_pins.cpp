// @brief Pins with notes: pins.geojson round trips, every malformed file refused with its file,
// line or feature and field, and the store that never overwrites a file it could not read.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "assets/analysis/pins.hpp"
#include "assets/scene/manifest.hpp"
#include "test_files.hpp"

using namespace wifixr::assets;
namespace fs = std::filesystem;
using wifixr::test::read_text;
using wifixr::test::scratch_dir;
using wifixr::test::write_text;

namespace {

const EnuFrame kFrame(GeoPoint{38.9869, -76.9426, 20.0});

std::vector<Pin> sample_pins() {
  const auto t = std::chrono::system_clock::from_time_t(1798000000);  // 2026-12-23T04:26:40Z
  return {
      make_pin(kFrame, {12.5, -40.25, 0.0}, PinCategory::kDeadZone, "behind the library, no signal",
               {{"eduroam/ch6", -88.5}, {"campus-guest/ch11", -91.0}}, "", t),
      make_pin(kFrame, {-130.0, 75.0, 18.3}, PinCategory::kInterference,
               "roof: \"two\" APs on ch 6 — ça grésille", {{"eduroam/ch6", -61.0}, {"lab/ch6", -63.25}},
               "channel eduroam/ch6 11", t + std::chrono::seconds(61)),
      make_pin(kFrame, {300.0, 300.0, 0.0}, PinCategory::kApCandidate, "", {}, "", t + std::chrono::hours(2)),
      make_pin(kFrame, {0.0, 0.0, 0.0}, PinCategory::kOther, "line one\nline two", {{"x", -100.0}},
               "add \"new ap\" 6 10,20", t + std::chrono::hours(30)),
  };
}

// One valid feature with `props` (a JSON object body) and `geometry`, in a collection.
std::string collection(const std::string& features) {
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}
std::string feature(
    const std::string& geometry = R"({"type": "Point", "coordinates": [-76.9426, 38.9869, 20]})",
    const std::string& props =
        R"("category": "other", "note": "", "created": "2026-12-22T04:30:00Z", "dbm": {}, "what_if": "")") {
  return R"({"type": "Feature", "geometry": )" + geometry + R"(, "properties": {)" + props + "}}";
}
const std::string kGood = feature();

std::string refusal(const std::string& text) {
  auto r = parse_pins("pins.geojson", text, kFrame);
  return r.ok() ? std::string("(accepted)") : r.error().message();
}

TEST(Pins, CategoriesHaveStableFileNames) {
  EXPECT_EQ(pin_category_name(PinCategory::kDeadZone), "dead_zone");
  EXPECT_EQ(pin_category_name(PinCategory::kInterference), "interference");
  EXPECT_EQ(pin_category_name(PinCategory::kApCandidate), "ap_candidate");
  EXPECT_EQ(pin_category_name(PinCategory::kOther), "other");
  for (PinCategory c : kPinCategories) EXPECT_EQ(parse_pin_category(pin_category_name(c)), c);
  EXPECT_FALSE(parse_pin_category("Dead_Zone"));
}

TEST(Pins, TimesAreUtcIso8601) {
  EXPECT_EQ(format_utc_iso8601(std::chrono::system_clock::from_time_t(0)), "1970-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_iso8601(std::chrono::system_clock::from_time_t(1798000000)), "2026-12-23T04:26:40Z");
  EXPECT_TRUE(is_utc_iso8601("2024-02-29T23:59:60Z"));
  for (const char* bad :
       {"2023-02-29T00:00:00Z", "2026-12-22 04:30:00Z", "2026-12-22T04:30:00", "2026-13-01T00:00:00Z",
        "2026-12-22T24:00:00Z", "2026-12-22T04:30:00+01:00", "yesterday"})
    EXPECT_FALSE(is_utc_iso8601(bad)) << bad;
}

TEST(Pins, MakePinPlacesTheSamePointInBothFrames) {
  const Pin p = make_pin(kFrame, {100.0, -50.0, 7.0}, PinCategory::kOther, "", {}, "");
  const glm::dvec3 back = kFrame.to_enu(p.position_geo);
  EXPECT_NEAR(back.x, 100.0, 1e-6);
  EXPECT_NEAR(back.y, -50.0, 1e-6);
  EXPECT_NEAR(back.z, 7.0, 1e-6);
  EXPECT_TRUE(is_utc_iso8601(p.created_utc)) << p.created_utc;
}

TEST(Pins, WriteThenReadGivesThePinsBackAndTheSameBytes) {
  const fs::path dir = scratch_dir("pins");
  const auto pins = sample_pins();
  ASSERT_TRUE(write_pins(dir / "pins.geojson", pins).ok());
  auto read = read_pins(dir / "pins.geojson", kFrame);
  ASSERT_TRUE(read.ok()) << read.error().message();
  ASSERT_EQ(read->size(), pins.size());
  for (std::size_t i = 0; i < pins.size(); ++i) {
    const Pin &a = pins[i], &b = (*read)[i];
    EXPECT_EQ(a.position_geo.lat_deg, b.position_geo.lat_deg) << i;  // exact: shortest round-trip decimals
    EXPECT_EQ(a.position_geo.lon_deg, b.position_geo.lon_deg) << i;
    EXPECT_EQ(a.position_geo.height_m, b.position_geo.height_m) << i;
    EXPECT_NEAR(a.position_enu_m.x, b.position_enu_m.x, 1e-6) << i;
    EXPECT_NEAR(a.position_enu_m.y, b.position_enu_m.y, 1e-6) << i;
    EXPECT_NEAR(a.position_enu_m.z, b.position_enu_m.z, 1e-6) << i;
    EXPECT_EQ(a.created_utc, b.created_utc);
    EXPECT_EQ(a.category, b.category);
    EXPECT_EQ(a.note, b.note);
    EXPECT_EQ(a.dbm, b.dbm);
    EXPECT_EQ(a.what_if, b.what_if);
  }
  // What was read writes the same bytes and reads back equal (ENU included).
  const std::string first = read_text(dir / "pins.geojson");
  ASSERT_TRUE(write_pins(dir / "again.geojson", *read).ok());
  EXPECT_EQ(read_text(dir / "again.geojson"), first);
  auto again = read_pins(dir / "again.geojson", kFrame);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, *read);
  // GeoJSON order: [lon, lat, height]; the members in a fixed order.
  EXPECT_NE(first.find("\"type\": \"FeatureCollection\""), std::string::npos) << first;
  const auto lon = first.find("-76.94"), lat = first.find("38.98");
  EXPECT_LT(lon, lat);
  EXPECT_LT(first.find("\"category\""), first.find("\"note\""));
  EXPECT_LT(first.find("\"created\""), first.find("\"dbm\""));
  EXPECT_LT(first.find("\"dbm\""), first.find("\"what_if\""));
}

TEST(Pins, AnEmptyCollectionAndTwoDimensionalPointsRead) {
  auto none = parse_pins("p", collection(""), kFrame);
  ASSERT_TRUE(none.ok()) << none.error().message();
  EXPECT_TRUE(none->empty());
  auto flat = parse_pins("p", collection(feature(R"({"type": "Point", "coordinates": [-76.9426, 38.9869]})")),
                         kFrame);
  ASSERT_TRUE(flat.ok()) << flat.error().message();
  EXPECT_EQ((*flat)[0].position_geo.height_m, 20.0);  // the origin's height: ENU z = 0
  EXPECT_NEAR((*flat)[0].position_enu_m.z, 0.0, 1e-6);
}

TEST(Pins, SyntaxErrorsNameLineAndColumn) {
  const std::string text = "{\n  \"type\": \"FeatureCollection\",\n  \"features\": [,]\n}\n";
  const std::string m = refusal(text);
  EXPECT_NE(m.find("pins.geojson:3:16: not valid JSON"), std::string::npos) << m;
  EXPECT_NE(refusal("").find("pins.geojson:1:1: not valid JSON"), std::string::npos) << refusal("");
  EXPECT_NE(refusal("[1, 2").find("pins.geojson:1:6: not valid JSON"), std::string::npos) << refusal("[1, 2");
  EXPECT_NE(refusal(std::string(300, '[')).find("pins.geojson: JSON nested deeper"), std::string::npos);
}

TEST(Pins, MalformedFilesAreRefusedNamingFeatureAndField) {
  const std::string props_head = R"("note": "", "created": "2026-12-22T04:30:00Z", "dbm": {}, "what_if": "")";
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"[]", "pins.geojson: expected a GeoJSON FeatureCollection object, got array"},
      {R"({"type": "Feature", "features": []})", "pins.geojson: type: expected \"FeatureCollection\""},
      {R"({"type": "FeatureCollection"})",
       "pins.geojson: features: expected an array of Features, got nothing"},
      {R"({"type": "FeatureCollection", "features": [], "crs": 1})", "pins.geojson: crs: unknown member"},
      {collection(kGood + ", 7"), "pins.geojson: feature 1: expected a Feature object, got number"},
      {collection(kGood + "," + feature(R"({"type": "LineString", "coordinates": [[0, 0], [1, 1]]})")),
       "pins.geojson: feature 1: geometry.type: expected \"Point\""},
      {collection(feature("null")),
       "pins.geojson: feature 0: geometry: expected a Point geometry object, got null"},
      {collection(feature(R"({"type": "Point", "coordinates": [1]})")),
       "pins.geojson: feature 0: geometry.coordinates: expected [lon_deg, lat_deg]"},
      {collection(feature(R"({"type": "Point", "coordinates": ["-76.9", 38.9]})")),
       "pins.geojson: feature 0: geometry.coordinates[0]: expected a number, got string"},
      {collection(feature(R"({"type": "Point", "coordinates": [-76.9, 91, 0]})")),
       "pins.geojson: feature 0: geometry.coordinates[1]: latitude 91 ° outside [-90, 90]"},
      {collection(feature(R"({"type": "Point", "coordinates": [181, 38.9, 0]})")),
       "pins.geojson: feature 0: geometry.coordinates[0]: longitude 181 ° outside [-180, 180]"},
      {collection(feature(R"({"type": "Point", "coordinates": [-76.9, 38.9, 1e6]})")),
       "pins.geojson: feature 0: geometry.coordinates[2]: height 1e+06 m outside"},
      {collection(kGood + "," + kGood + "," + kGood + "," +
                  feature(R"({"type": "Point", "coordinates": [0, 0, 0]})",
                          R"("category": "deadzone", )" + props_head)),
       "pins.geojson: feature 3: properties.category: unknown category 'deadzone' (expected dead_zone, "
       "interference, ap_candidate, other)"},
      {collection(feature(R"({"type": "Point", "coordinates": [0, 0, 0]})", props_head)),
       "pins.geojson: feature 0: properties.category: missing"},
      {collection(feature(
           R"({"type": "Point", "coordinates": [0, 0, 0]})",
           R"("category": "other", "note": 5, "created": "2026-12-22T04:30:00Z", "dbm": {}, "what_if": "")")),
       "pins.geojson: feature 0: properties.note: expected a string, got number"},
      {collection(
           feature(R"({"type": "Point", "coordinates": [0, 0, 0]})",
                   R"("category": "other", "note": "", "created": "22/12/2026", "dbm": {}, "what_if": "")")),
       "pins.geojson: feature 0: properties.created: expected UTC ISO-8601"},
      {collection(feature(
           R"({"type": "Point", "coordinates": [0, 0, 0]})",
           R"("category": "other", "note": "", "created": "2026-12-22T04:30:00Z", "dbm": [], "what_if": "")")),
       "pins.geojson: feature 0: properties.dbm: expected an object network → dBm, got array"},
      {collection(feature(
           R"({"type": "Point", "coordinates": [0, 0, 0]})",
           R"("category": "other", "note": "", "created": "2026-12-22T04:30:00Z", "dbm": {"eduroam/ch6": "-70"}, "what_if": "")")),
       "pins.geojson: feature 0: properties.dbm.eduroam/ch6: expected a number of dBm, got string"},
      {collection(feature(
           R"({"type": "Point", "coordinates": [0, 0, 0]})",
           R"("category": "other", "note": "", "created": "2026-12-22T04:30:00Z", "dbm": {"a": 67}, "what_if": "")")),
       "pins.geojson: feature 0: properties.dbm.a: value 67 dBm outside"},
      {collection(
           feature(R"({"type": "Point", "coordinates": [0, 0, 0]})",
                   R"("category": "other", "note": "", "created": "2026-12-22T04:30:00Z", "dbm": {})")),
       "pins.geojson: feature 0: properties.what_if: missing"},
      {collection(feature(R"({"type": "Point", "coordinates": [0, 0, 0]})",
                          R"("colour": "red", "category": "other", )" + props_head)),
       "pins.geojson: feature 0: properties.colour: unknown member"},
      {collection(
           R"({"type": "Feature", "id": 3, "geometry": {"type": "Point", "coordinates": [0, 0]}, "properties": {}})"),
       "pins.geojson: feature 0: id: unknown member"},
  };
  for (const auto& c : cases)
    EXPECT_NE(refusal(c.text).find(c.message), std::string::npos)
        << refusal(c.text) << "\n  expected: " << c.message;
}

TEST(Pins, WritingRefusesAPinTheReaderWouldRefuse) {
  const fs::path dir = scratch_dir("pins");
  auto pins = sample_pins();
  pins[1].dbm["eduroam/ch6"] = std::nan("");
  const wifixr::Status s = write_pins(dir / "pins.geojson", pins);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("pin 1: properties.dbm.eduroam/ch6"), std::string::npos)
      << s.error().message();
  EXPECT_FALSE(fs::exists(dir / "pins.geojson"));
}

TEST(Pins, ReadingAFolderOrAMissingFileSaysSo) {
  const fs::path dir = scratch_dir("pins");
  auto missing = read_pins(dir / "pins.geojson", kFrame);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, wifixr::ErrorKind::kNotFound);
  fs::create_directories(dir / "folder.geojson");
  auto folder = read_pins(dir / "folder.geojson", kFrame);
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message().find("not a regular file (a directory)"), std::string::npos);
}

TEST(Pins, PinsPathIsBesideTheManifest) {
  SceneManifest m;
  m.file = "/campus/north/scene.json";
  EXPECT_EQ(pins_path(m), fs::path("/campus/north/pins.geojson"));
}

TEST(PinStore, StartsEmptyWithoutAFileAndWritesAtomicallyOnEveryChange) {
  const fs::path dir = scratch_dir("pins");
  auto store = PinStore::open(dir / "pins.geojson", kFrame);
  EXPECT_TRUE(store.writable());
  EXPECT_TRUE(store.pins().empty());
  EXPECT_FALSE(fs::exists(dir / "pins.geojson"));
  const auto pins = sample_pins();
  for (const Pin& p : pins) ASSERT_TRUE(store.add(p).ok());
  auto on_disk = read_pins(dir / "pins.geojson", kFrame);
  ASSERT_TRUE(on_disk.ok());
  EXPECT_EQ(on_disk->size(), 4u);
  // Atomic: every write is a new file renamed into place (a new inode), and no temporary stays.
  struct stat before {};
  ASSERT_EQ(::stat((dir / "pins.geojson").c_str(), &before), 0);
  ASSERT_TRUE(store.remove(1).ok());
  struct stat after {};
  ASSERT_EQ(::stat((dir / "pins.geojson").c_str(), &after), 0);
  EXPECT_NE(before.st_ino, after.st_ino);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
  on_disk = read_pins(dir / "pins.geojson", kFrame);
  ASSERT_TRUE(on_disk.ok());
  ASSERT_EQ(on_disk->size(), 3u);
  EXPECT_EQ((*on_disk)[1].note, pins[2].note);
  EXPECT_FALSE(store.remove(3).ok());
  // A new store on the same folder loads what was saved.
  auto reopened = PinStore::open(dir / "pins.geojson", kFrame);
  EXPECT_TRUE(reopened.writable());
  EXPECT_EQ(reopened.pins(), *on_disk);
}

TEST(PinStore, NeverOverwritesABrokenFileUntilTheUserResolvesIt) {
  const fs::path dir = scratch_dir("pins");
  const fs::path file = dir / "pins.geojson";
  const std::string broken = collection(feature(
      R"({"type": "Point", "coordinates": [0, 0, 0]})",
      R"("category": "deadzone", "note": "hand edit", "created": "2026-12-22T04:30:00Z", "dbm": {}, "what_if": "")"));
  write_text(file, broken);
  auto store = PinStore::open(file, kFrame);
  ASSERT_FALSE(store.writable());
  ASSERT_TRUE(store.load_error());
  EXPECT_NE(store.load_error()->message().find("feature 0: properties.category: unknown category 'deadzone'"),
            std::string::npos)
      << store.load_error()->message();
  const wifixr::Status add = store.add(sample_pins()[0]);
  ASSERT_FALSE(add.ok());
  EXPECT_NE(add.error().message().find("not saved"), std::string::npos) << add.error().message();
  EXPECT_NE(add.error().message().find("unknown category 'deadzone'"), std::string::npos);
  EXPECT_FALSE(store.remove(0).ok());
  EXPECT_TRUE(store.pins().empty());
  EXPECT_EQ(read_text(file), broken);  // untouched

  // Resolved by fixing the file and reloading.
  std::string fixed = broken;
  fixed.replace(fixed.find("deadzone"), 8, "dead_zone");
  write_text(file, fixed);
  ASSERT_TRUE(store.reload().ok());
  EXPECT_TRUE(store.writable());
  ASSERT_EQ(store.pins().size(), 1u);
  EXPECT_EQ(store.pins()[0].note, "hand edit");
  ASSERT_TRUE(store.add(sample_pins()[0]).ok());
  EXPECT_EQ(read_pins(file, kFrame)->size(), 2u);

  // Or by setting the broken file aside (renamed, kept).
  write_text(file, "{ not json");
  EXPECT_FALSE(store.reload().ok());
  EXPECT_FALSE(store.writable());
  EXPECT_NE(store.load_error()->message().find(":1:4: not valid JSON"), std::string::npos)
      << store.load_error()->message();
  auto aside = store.set_aside_broken_file();
  ASSERT_TRUE(aside.ok()) << aside.error().message();
  EXPECT_EQ(read_text(*aside), "{ not json");
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(store.writable());
  ASSERT_TRUE(store.add(sample_pins()[2]).ok());
  EXPECT_EQ(read_pins(file, kFrame)->size(), 1u);
  EXPECT_FALSE(store.set_aside_broken_file().ok());  // nothing to resolve now
}

TEST(PinStore, RefusesToDropAnEditMadeOnDiskSinceItRead) {
  const fs::path dir = scratch_dir("pins");
  const fs::path file = dir / "pins.geojson";
  auto store = PinStore::open(file, kFrame);
  ASSERT_TRUE(store.add(sample_pins()[0]).ok());
  std::string edited = read_text(file);
  edited.replace(edited.find("behind the library"), 6, "BEHIND");
  write_text(file, edited);
  const wifixr::Status s = store.add(sample_pins()[1]);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("changed on disk since it was read"), std::string::npos)
      << s.error().message();
  EXPECT_EQ(read_text(file), edited);
  ASSERT_EQ(store.pins().size(), 1u);  // unchanged by the refused add
  ASSERT_TRUE(store.reload().ok());
  EXPECT_EQ(store.pins()[0].note.substr(0, 6), "BEHIND");
  ASSERT_TRUE(store.add(sample_pins()[1]).ok());
}

TEST(PinStore, AFailedWriteLeavesTheStoreAsItWas) {
  const fs::path dir = scratch_dir("pins");
  write_text(dir / "blocker", "a file where the folder would be\n");
  auto store = PinStore::open(dir / "blocker" / "pins.geojson", kFrame);
  EXPECT_TRUE(store.writable());  // nothing there to read yet
  const wifixr::Status s = store.add(sample_pins()[0]);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("blocker"), std::string::npos) << s.error().message();
  EXPECT_TRUE(store.pins().empty());
  EXPECT_EQ(read_text(dir / "blocker"), "a file where the folder would be\n");
}

}  // namespace
