#!/bin/sh
# @brief `wifixr import-campus` end to end: exit codes 0/1/2, the printed summary (imported and
# skipped by reason), a scene folder that `wifixr render` opens, inputs left untouched.
set -u
exe=$1
data=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
. "$(dirname "$0")/../support/cli_expect.sh"
before=$(cat "$data"/* | cksum)
expect 0 "help" -- "$exe" import-campus --help
has "$out/stdout" "--geojson"
has "$out/stdout" "--tree-dbh"
expect 2 "missing --out" -- "$exe" import-campus --geojson "$data/small_campus.geojson"
expect 1 "no sources" -- "$exe" import-campus --out "$out/none"
has "$out/stderr" "at least one of --geojson"
expect 0 "import the small campus" -- "$exe" import-campus --out "$out/campus" --geojson "$data/small_campus.geojson" \
  --trees "$data/small_trees.csv" --tree-dbh dbh_cm --tree-species common_name --map-px 256
has "$out/stdout" "footprints: 5 buildings, 1 building parts, 7 polygons"
has "$out/stdout" "triangles:  116"
has "$out/stdout" "trees:      20 (16 heights estimated from DBH), 1 outside the campus bounds dropped, 1 rows rejected"
has "$out/stdout" "skipped (not a building): 1"
has "$out/stdout" "feature 'way/2001'"
has "$out/stdout" "skipped (not a polygon): 1"
has "$out/stdout" "small_trees.csv:23: lon not a number"
for f in scene.json buildings.glb tree.glb map.png trees.csv; do
  [ -s "$out/campus/$f" ] || { echo "FAIL: $f missing"; fails=$((fails + 1)); }
done
expect 0 "render the imported scene" -- "$exe" render --scene "$out/campus/scene.json" --size 64x48 --volume none --out "$out/frame.png"
[ -s "$out/frame.png" ] || { echo "FAIL: no rendered frame"; fails=$((fails + 1)); }
expect 0 "a mix: GeoJSON, .osm, CityJSON (UTM) and a map image with bounds" -- "$exe" import-campus --out "$out/mix" \
  --geojson "$data/small_campus.geojson" --osm "$data/small_campus.osm" --cityjson "$data/west_hall.city.json" \
  --map "$out/campus/map.png" --map-bounds 38.9850,-76.9450,38.9890,-76.9400 --origin 38.9869,-76.9426
has "$out/stdout" "footprints: 6 buildings, 1 building parts, 8 polygons"
has "$out/stdout" "CityJSON:   1 buildings, 0 building parts"
has "$out/stdout" "triangles:  140"
has "$out/stdout" "skipped (not a polygon): 2"
has "$out/stdout" "feature 'way/501': open way"
has "$out/stdout" "map:        $out/campus/map.png"
[ -s "$out/mix/map.png" ] || { echo "FAIL: map image not carried into the scene"; fails=$((fails + 1)); }
expect 0 "render the mixed scene" -- "$exe" render --scene "$out/mix/scene.json" --size 64x48 --volume none --out "$out/mix.png"
expect 1 "map without bounds" -- "$exe" import-campus --out "$out/nb" --geojson "$data/small_campus.geojson" --map "$out/campus/map.png"
has "$out/stderr" "needs its bounds"
expect 1 "unsupported CityJSON CRS" -- "$exe" import-campus --out "$out/c" --cityjson "$data/rd_new.city.json"
has "$out/stderr" "rd_new.city.json: metadata.referenceSystem"
has "$out/stderr" "EPSG:7415 is not supported"
expect 1 "CSV without coordinates" -- "$exe" import-campus --out "$out/d" --geojson "$data/small_campus.geojson" \
  --trees "$data/trees_no_coords.csv"
has "$out/stderr" "trees_no_coords.csv:1: no coordinate columns"
expect 1 "bad CRS option" -- "$exe" import-campus --out "$out/e" --cityjson "$data/rd_new.city.json" --cityjson-crs EPSG:3857
has "$out/stderr" "EPSG:3857 is not supported"
after=$(cat "$data"/* | cksum)
[ "$before" = "$after" ] || { echo "FAIL: inputs changed"; fails=$((fails + 1)); }
finish
