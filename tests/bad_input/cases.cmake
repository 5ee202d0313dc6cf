# The bad-input cases (see CMakeLists.txt). EXPECT is an ECMAScript regex searched in the one
# stderr line; @IN@ is tests/bad_input/inputs. Square brackets that do not pair up would break
# CMake's list splitting: write them as \x5b and \x5d. docs/robustness.md lists them as a table.

# --- Scene files and the command line (io/scene.hpp), through column_collapse ---------------
sphdem_bad_input(NAME scene_missing DRIVER column_collapse
  EXPECT [[scene file not found: .*no_such_scene\.toml]] ARGS --scene @IN@/no_such_scene.toml)
sphdem_bad_input(NAME scene_is_folder DRIVER column_collapse
  EXPECT [[scene file .*inputs is a directory]] ARGS --scene @IN@)
sphdem_bad_input(NAME scene_garbled DRIVER column_collapse
  EXPECT [[cannot parse scene file .*garbled\.toml: .* at line 1]] ARGS --scene @IN@/garbled.toml)
sphdem_bad_input(NAME scene_binary_garbage DRIVER column_collapse
  EXPECT [[cannot parse scene file .*binary_garbage\.toml]] ARGS --scene @IN@/binary_garbage.toml)
sphdem_bad_input(NAME scene_duplicate_key DRIVER column_collapse
  EXPECT [[cannot parse scene file .*duplicate_key\.toml: .*end]] ARGS --scene @IN@/duplicate_key.toml)
sphdem_bad_input(NAME scene_wrong_type DRIVER column_collapse
  EXPECT [[scene key 'material\.density' must be a number]] ARGS --scene @IN@/wrong_type.toml)
sphdem_bad_input(NAME scene_unknown_key DRIVER column_collapse
  EXPECT [[unknown scene key: materail\.density \(not used by column_collapse\)]] ARGS --scene @IN@/unknown_key.toml)
sphdem_bad_input(NAME set_unknown_key DRIVER column_collapse
  EXPECT [[unknown scene key: column\.widht]] ARGS --set column.widht=0.3)
sphdem_bad_input(NAME set_float_for_integer DRIVER column_collapse
  EXPECT [[scene key 'time\.frames' must be an integer]] ARGS --set time.frames=1.5)
sphdem_bad_input(NAME set_number_for_bool DRIVER column_collapse
  EXPECT [[scene key 'numerics\.gradient_correction' must be true or false]] ARGS --set numerics.gradient_correction=3)
sphdem_bad_input(NAME set_integer_overflow DRIVER column_collapse
  EXPECT [[scene key 'time\.frames' = 99999999999 is out of range]] ARGS --set time.frames=99999999999)
sphdem_bad_input(NAME set_without_key DRIVER column_collapse
  EXPECT [[--set expects key=value, got '=3']] ARGS --set =3)
sphdem_bad_input(NAME set_into_a_value DRIVER column_collapse
  EXPECT [[--set: 'dim' is not a table]] ARGS --set dim.x=3)
sphdem_bad_input(NAME model_unknown DRIVER column_collapse
  EXPECT [[material\.model must be "drucker_prager" or "mu_i", got "granite"]] ARGS --set material.model=granite)
sphdem_bad_input(NAME model_key_of_other_model DRIVER column_collapse
  EXPECT [[material\.friction_deg is a drucker_prager key; material\.model = "mu_i" reads]]
  ARGS --set material.model=mu_i --set material.friction_deg=30)
sphdem_bad_input(NAME cli_unknown_argument DRIVER column_collapse
  EXPECT [[unknown argument '--frobnicate']] ARGS --frobnicate)
sphdem_bad_input(NAME cli_missing_value DRIVER column_collapse
  EXPECT [[missing value after --scene]] ARGS --out @OUT@ --scene)

sphdem_bad_input(NAME frames_negative DRIVER column_collapse
  EXPECT [[time\.frames must be >= 1, got -3]] ARGS --set time.frames=-3)
sphdem_bad_input(NAME dx_too_fine DRIVER column_collapse
  EXPECT [[column: dx = 1e-09 m gives about .* particles, above the 2e9]] ARGS --set resolution.dx=1e-9)

# --- Physical values ----------------------------------------------------------------------
sphdem_bad_input(NAME density_negative DRIVER column_collapse
  EXPECT [[density must be > 0, got -1]] ARGS --set material.density=-1)
sphdem_bad_input(NAME density_nan DRIVER column_collapse
  EXPECT [[scene key 'material\.density' must be a finite number, got nan]] ARGS --set material.density=nan)
sphdem_bad_input(NAME young_zero DRIVER column_collapse
  EXPECT [[young must be positive and finite, got 0]] ARGS --set material.young=0)
sphdem_bad_input(NAME dx_zero DRIVER column_collapse
  EXPECT [[dx must be > 0, got 0]] ARGS --set resolution.dx=0)
sphdem_bad_input(NAME time_end_negative DRIVER column_collapse
  EXPECT [[time\.end must be > 0]] ARGS --set time.end=-1)
sphdem_bad_input(NAME cfl_infinite DRIVER column_collapse
  EXPECT [[scene key 'numerics\.cfl' must be a finite number, got inf]] ARGS --set numerics.cfl=inf)
sphdem_bad_input(NAME poisson_half DRIVER column_collapse
  EXPECT [[poisson must be in \(-1, 0\.5\), got 0\.5]] ARGS --set material.poisson=0.5)
sphdem_bad_input(NAME friction_above_90 DRIVER column_collapse
  EXPECT [[friction_deg must be in \x5b0, 90\), got 95]] ARGS --set material.friction_deg=95)
sphdem_bad_input(NAME dimension_4 DRIVER column_collapse
  EXPECT [[dim must be 2 or 3, got 4]] ARGS --set dim=4)
sphdem_bad_input(NAME kernel_unknown DRIVER column_collapse
  EXPECT [[resolution\.kernel must be "wendland_c2", "cubic_spline" or "wendland_c4", got "foo"]] ARGS --set resolution.kernel=foo)
sphdem_bad_input(NAME skin_above_1 DRIVER column_collapse
  EXPECT [[numerics\.skin must be in \x5b0, 1\x5d, got 2]] ARGS --set numerics.skin=2)
sphdem_bad_input(NAME sphere_radius_zero DRIVER hertz_impact
  EXPECT [[radius must be > 0, got 0]] ARGS --set sphere.radius=0)
sphdem_bad_input(NAME restitution_above_1 DRIVER hertz_impact
  EXPECT [[contact\.restitution must be in \(0, 1\x5d, got 1\.5]] ARGS --set contact.restitution=1.5)
sphdem_bad_input(NAME damping_unknown DRIVER hertz_impact
  EXPECT [[contact\.damping must be "tsuji" or "kuwabara_kono", got "foo"]] ARGS --set contact.damping=foo)
sphdem_bad_input(NAME dem_scalar_unknown DRIVER hertz_impact
  EXPECT [[numerics\.scalar must be "double" or "float", got "half"]] ARGS --set numerics.scalar=half)
sphdem_bad_input(NAME rock_bed_dx_not_whole DRIVER rock_bed
  EXPECT [[bed\.height / resolution\.dx must be a whole number >= 2, got 7\.5]] ARGS --set resolution.dx=0.04)
sphdem_bad_input(NAME sphere_young_negative DRIVER hertz_impact
  EXPECT [[body 'sphere': young must be > 0 Pa, got -1]] ARGS --set sphere.young=-1)
sphdem_bad_input(NAME rock_count_negative DRIVER rock_impact
  EXPECT [[rocks\.count must be >= 0]] ARGS --set rocks.count=-1)
sphdem_bad_input(NAME rock_shape_unknown DRIVER rock_impact
  EXPECT [[rocks\.shape must be "scan" or "sphere", got "cube"]] ARGS --set rocks.shape=cube)
sphdem_bad_input(NAME rocks_do_not_fit DRIVER rock_impact
  EXPECT [[rocks of radius 5.* m do not fit in the soil block]] ARGS --set rocks.radius=5)

# --- Rock folders and meshes (model/rock_library.hpp, geometry/stl.hpp, solid_check.hpp) -----
set(_scan --set rocks.shape=scan --set rocks.count=1)
sphdem_bad_input(NAME rock_folder_missing DRIVER rock_impact
  EXPECT [[rock library '.*no_such_folder': not a directory]] ARGS ${_scan} --set rocks.library=@IN@/no_such_folder)
sphdem_bad_input(NAME rock_folder_empty DRIVER rock_impact
  EXPECT [[rock library '.*rocks_empty': no rock meshes]] ARGS ${_scan} --set rocks.library=@IN@/rocks_empty)
sphdem_bad_input(NAME rock_mesh_open DRIVER rock_impact
  EXPECT [[mesh '.*open\.stl': not closed: .* boundary edge]] ARGS ${_scan} --set rocks.library=@IN@/rocks_open)
sphdem_bad_input(NAME rock_mesh_self_intersecting DRIVER rock_impact
  EXPECT [[mesh '.*two_cubes\.stl': self-intersecting: triangles [0-9]+ and [0-9]+ cross]]
  ARGS ${_scan} --set rocks.library=@IN@/rocks_self_intersecting)
sphdem_bad_input(NAME rock_mesh_zero_volume DRIVER rock_impact
  EXPECT [[mesh '.*flat\.stl': .*(no volume|degenerate|no triangles)]] ARGS ${_scan} --set rocks.library=@IN@/rocks_flat)
sphdem_bad_input(NAME rock_mesh_garbage DRIVER rock_impact
  EXPECT [['.*garbage\.stl' is neither binary STL .* nor ASCII STL]] ARGS ${_scan} --set rocks.library=@IN@/rocks_garbage)
sphdem_bad_input(NAME rock_mesh_truncated DRIVER rock_impact
  EXPECT [['.*cut\.stl' is neither binary STL]] ARGS ${_scan} --set rocks.library=@IN@/rocks_truncated)
sphdem_bad_input(NAME rock_mesh_nan DRIVER rock_impact
  EXPECT [[mesh '.*nan\.stl': non-finite vertex coordinate]] ARGS ${_scan} --set rocks.library=@IN@/rocks_nan)
sphdem_bad_input(NAME rock_mesh_millimetres DRIVER rock_impact
  EXPECT [[mesh '.*cube_mm\.stl': largest extent .* wrong units]] ARGS ${_scan} --set rocks.library=@IN@/rocks_millimetres)
sphdem_bad_input(NAME rock_csv_not_a_number DRIVER rock_impact
  EXPECT [[rock library '.*library\.csv': volume_original_m3 is not a number]] ARGS ${_scan} --set rocks.library=@IN@/rocks_bad_csv)
sphdem_bad_input(NAME rock_csv_missing_mesh DRIVER rock_impact
  EXPECT [[cannot open '.*missing\.stl']] ARGS ${_scan} --set rocks.library=@IN@/rocks_missing_mesh)
sphdem_bad_input(NAME mixture_rock_mesh_open DRIVER build_mixture
  EXPECT [[mesh '.*open\.stl': not closed]] ARGS --set rocks.library=@IN@/rocks_open)

# --- Rock content and sizes -----------------------------------------------------------------
sphdem_bad_input(NAME mixture_content_above DRIVER build_mixture
  EXPECT [[rocks\.content must be in \x5b0, 0\.3\x5d]] ARGS --set rocks.content=0.7)
sphdem_bad_input(NAME mixture_content_negative DRIVER build_mixture
  EXPECT [[rocks\.content must be in \x5b0, 0\.3\x5d]] ARGS --set rocks.content=-0.1)
sphdem_bad_input(NAME mixture_rocks_larger_than_body DRIVER build_mixture
  EXPECT [[rocks: target rock volume .* is below one rock of size_min]] ARGS --set rocks.size_min=80 --set rocks.size_max=100)
sphdem_bad_input(NAME slope_house_content_above DRIVER slope_house
  EXPECT [[rocks\.content must be in \x5b0, 0\.3\x5d \(a fraction\), got 0\.61]] ARGS --set rocks.content=0.61)
sphdem_bad_input(NAME terrain_content_above DRIVER terrain_landslide
  EXPECT [[rocks\.content must be in \x5b0, 0\.3\x5d \(a fraction\), got 0\.9]] ARGS --set rocks.content=0.9)

# --- Terrain rasters (geometry/terrain.hpp), through terrain_landslide --------------------------
sphdem_bad_input(NAME terrain_missing DRIVER terrain_landslide
  EXPECT [[terrain '.*no_such_terrain\.asc': cannot open]] ARGS --set terrain.file=@IN@/no_such_terrain.asc)
sphdem_bad_input(NAME terrain_only_nodata DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain_nodata\.asc': every cell is NODATA]] ARGS --set terrain.file=@IN@/terrain_nodata.asc)
sphdem_bad_input(NAME terrain_truncated DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain_truncated\.asc': expected 12 values]] ARGS --set terrain.file=@IN@/terrain_truncated.asc)
sphdem_bad_input(NAME terrain_bad_header DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain_bad_header\.asc': bad header value for ncols]] ARGS --set terrain.file=@IN@/terrain_bad_header.asc)
sphdem_bad_input(NAME terrain_header_too_large DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain_huge_header\.asc': header asks for 100000 x 100000 cells]] ARGS --set terrain.file=@IN@/terrain_huge_header.asc)
sphdem_bad_input(NAME terrain_zero_cell DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain_zero_cell\.asc': header needs .*cellsize > 0]] ARGS --set terrain.file=@IN@/terrain_zero_cell.asc)
sphdem_bad_input(NAME terrain_text_value DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain_text\.asc': expected 12 values, .*non-number at row 1]] ARGS --set terrain.file=@IN@/terrain_text.asc)
sphdem_bad_input(NAME terrain_geotiff_without_gdal DRIVER terrain_landslide
  EXPECT [[terrain '.*terrain\.tif': this build reads only ESRI ASCII]] ARGS --set terrain.file=@IN@/terrain.tif)

# --- Other drivers' tables ------------------------------------------------------------------
sphdem_bad_input(NAME slope_layer_not_a_table DRIVER slope_stability
  EXPECT [[scene key 'slope\.layer' must be an array of tables]] ARGS --set slope.layer=3)
sphdem_bad_input(NAME study_driver_missing DRIVER slope_house_study
  EXPECT [[slope_house driver not found \(set study\.driver to its path\): '.*no_such_driver']] ARGS --set study.driver=@IN@/no_such_driver)
sphdem_bad_input(NAME study_seeds_zero DRIVER slope_house_study
  EXPECT [[study\.seeds must be at least 1, got 0]] ARGS --set study.seeds=0)
sphdem_bad_input(NAME study_content_above DRIVER slope_house_study
  EXPECT [[study\.contents: each content must be in \x5b0, 0\.3\x5d]] ARGS "--set" "study.contents=[0.0, 0.8]")

# --- Output folder and disk ------------------------------------------------------------------
sphdem_bad_input(NAME out_folder_is_a_file DRIVER column_collapse NO_PREFILL
  EXPECT [[output folder '.*not_a_folder\.txt/run': cannot create it]] ARGS --out @IN@/not_a_folder.txt/run)
# A full disk, simulated with RLIMIT_FSIZE (SIGXFSZ ignored, so writes fail with EFBIG as on
# ENOSPC): the run stops naming the file; the earlier outputs and every .json/.pvd left stay valid.
sphdem_bad_input(NAME disk_full DRIVER column_collapse FSIZE_KB 16 VALID_JSON
  EXPECT [[cannot write .*: File too large \(disk full\?\)]]
  ARGS --set resolution.dx=0.012 --set time.end=0.2 --set time.frames=10)

# --- Checkpoints and restarts (io/checkpoint.hpp; ck_* are made by inputs/make_checkpoints.py) ---
sphdem_bad_input(NAME restart_no_checkpoint DRIVER column_collapse
  EXPECT [[--restart .*: no checkpoint there \(.*checkpoint\.bin not found]] ARGS --restart @OUT@)
sphdem_bad_input(NAME restart_no_folder DRIVER column_collapse
  EXPECT [[--restart .*no_such_run: no such folder]] ARGS --restart @IN@/no_such_run)
sphdem_bad_input(NAME restart_with_set DRIVER column_collapse
  EXPECT [[--restart .* takes no --scene, --set or --out]] ARGS --restart @IN@/ck_other_driver --set dim=3)
sphdem_bad_input(NAME checkpoint_garbage DRIVER column_collapse
  EXPECT [[checkpoint .*ck_garbage/checkpoint\.bin: not a sphdem checkpoint]] ARGS --restart @IN@/ck_garbage)
sphdem_bad_input(NAME checkpoint_truncated DRIVER column_collapse
  EXPECT [[checkpoint .*ck_truncated/checkpoint\.bin: truncated]] ARGS --restart @IN@/ck_truncated)
sphdem_bad_input(NAME checkpoint_corrupt DRIVER column_collapse
  EXPECT [[checkpoint .*ck_corrupt/checkpoint\.bin: corrupt \(checksum mismatch\)]] ARGS --restart @IN@/ck_corrupt)
sphdem_bad_input(NAME checkpoint_version DRIVER column_collapse
  EXPECT [[checkpoint .*: format version 99, this build reads version 1]] ARGS --restart @IN@/ck_version)
sphdem_bad_input(NAME checkpoint_other_driver DRIVER column_collapse
  EXPECT [[checkpoint .*ck_other_driver/checkpoint\.bin was written by rock_impact, not column_collapse]]
  ARGS --restart @IN@/ck_other_driver)
sphdem_bad_input(NAME checkpoint_other_build DRIVER column_collapse
  EXPECT [[checkpoint .*: the built-in scene of column_collapse has changed since it was written]]
  ARGS --restart @IN@/ck_other_build)
sphdem_bad_input(NAME checkpoint_interval_negative DRIVER column_collapse
  EXPECT [[checkpoint\.interval_s must be >= 0, got -1]] ARGS --set checkpoint.interval_s=-1)

# The physical checks' limits (issue 13): a factor below 1 would accept nothing physical.
sphdem_bad_input(NAME slope_house_speed_factor_below_one DRIVER slope_house
  EXPECT [[checks\.speed_factor must be >= 1]] ARGS --set checks.speed_factor=0.9)
sphdem_bad_input(NAME terrain_balance_error_zero DRIVER terrain_landslide
  EXPECT [[checks\.max_balance_error must be > 0]] ARGS --set checks.max_balance_error=0)

# --- Slope layout (slope_house, model/slope_layout.hpp) ------------------------------------
sphdem_bad_input(NAME slope_house_layout_unknown DRIVER slope_house
  EXPECT [[slope\.layout must be "channel" or "open", got "valley"]] ARGS --set slope.layout=valley)
sphdem_bad_input(NAME slope_house_margin_in_channel DRIVER slope_house
  EXPECT [[slope\.margin applies to slope\.layout = "open" only]] ARGS --set slope.margin=5)
sphdem_bad_input(NAME slope_house_margin_below_layers DRIVER slope_house
  EXPECT [[slope\.margin must be >= resolution\.boundary_layers x resolution\.dx \(2\.4]] ARGS --set slope.layout=open --set slope.margin=1)
# --- The house (slope_house) -----------------------------------------------------------------
sphdem_bad_input(NAME slope_house_house_wider_than_channel DRIVER slope_house
  EXPECT [[house\.width \(7\.0+ m\) is wider than the channel \(6\.039.* m\); use slope\.layout = "open"]] ARGS --set house.width=7)
sphdem_bad_input(NAME slope_house_house_length_negative DRIVER slope_house
  EXPECT [[house\.length must be > 0, got -1]] ARGS --set house.length=-1)
