# Exit codes and error messages of the tandem command line. Run by ctest as
#   cmake -DTANDEM=<tandem binary> -DSRC=<repo root> -P tests/app/cli_exit_codes.cmake
# in the build tree. 0: success; 2: bad user input (a config, scenario or flag), with a message on stderr.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED TANDEM OR NOT DEFINED SRC)
  message(FATAL_ERROR "run with -DTANDEM=<path to tandem> -DSRC=<repo root>")
endif()
if(NOT EXISTS "${TANDEM}")
  message(FATAL_ERROR "tandem binary not found: ${TANDEM}")
endif()

set(TMP "${CMAKE_CURRENT_BINARY_DIR}/cli_exit_codes_tmp")
file(REMOVE_RECURSE "${TMP}")
file(MAKE_DIRECTORY "${TMP}")

set(failures 0)

# run_tandem(<name> <expected exit code> [TIMEOUT <s>] [LAUNCHER <cmd...>] ARGS <args...> [STDERR <substring>...]
#            [STDOUT <substring>...])
# TIMEOUT defaults to 240 s. LAUNCHER runs before the binary (an env wrapper, or `sh -c SCRIPT` with the binary as $0).
function(run_tandem name expected)
  cmake_parse_arguments(PARSE_ARGV 2 RT "" "TIMEOUT" "LAUNCHER;ARGS;STDERR;STDOUT")
  if(NOT DEFINED RT_TIMEOUT)
    set(RT_TIMEOUT 240)
  endif()
  execute_process(COMMAND ${RT_LAUNCHER} "${TANDEM}" ${RT_ARGS}
                  WORKING_DIRECTORY "${SRC}"
                  RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out
                  ERROR_VARIABLE err
                  TIMEOUT ${RT_TIMEOUT})
  set(ok TRUE)
  if(NOT "${rc}" STREQUAL "${expected}")
    message(SEND_ERROR "[${name}] tandem ${RT_ARGS}: exit code '${rc}' within ${RT_TIMEOUT} s, expected ${expected}")
    set(ok FALSE)
  endif()
  foreach(part IN LISTS RT_STDERR)
    string(FIND "${err}" "${part}" pos)
    if(pos EQUAL -1)
      message(SEND_ERROR "[${name}] tandem ${RT_ARGS}: stderr lacks '${part}'")
      set(ok FALSE)
    endif()
  endforeach()
  foreach(part IN LISTS RT_STDOUT)
    string(FIND "${out}" "${part}" pos)
    if(pos EQUAL -1)
      message(SEND_ERROR "[${name}] tandem ${RT_ARGS}: stdout lacks '${part}'")
      set(ok FALSE)
    endif()
  endforeach()
  if(ok)
    message(STATUS "[${name}] ok (exit ${rc})")
  else()
    message(STATUS "[${name}] stdout:\n${out}\n[${name}] stderr:\n${err}")
    math(EXPR n "${failures} + 1")
    set(failures ${n} PARENT_SCOPE)
  endif()
endfunction()

# ---- a valid config and scenario -------------------------------------------------------------------------
run_tandem(check_paper 0 ARGS check STDOUT "configs/paper.yaml: ok")
run_tandem(check_paper_explicit 0 ARGS --config configs/paper.yaml check)
run_tandem(check_boxes 0 ARGS check configs/scenarios/boxes.yaml STDOUT "configs/scenarios/boxes.yaml: ok")
# The key reference from the sections' lists: a key of a nested map, a choice with its spellings, a renamed key.
run_tandem(check_keys 0 ARGS check --keys STDOUT "| `terrain.passages.elbow_prob` | number | [0.0, 1.0] |"
           "| `ppo.activation` | choice | elu \\| relu \\| tanh |" "| `observation.noise.lin_vel` | number |")

# ---- a bad config: paper.yaml with R_wp: -1 --------------------------------------------------------------
file(READ "${SRC}/configs/paper.yaml" paper)
string(REGEX REPLACE "\n  R_wp: [^\n]*" "\n  R_wp: -1" bad_paper "${paper}")
if(bad_paper STREQUAL paper)
  message(FATAL_ERROR "could not find the R_wp line in configs/paper.yaml")
endif()
file(WRITE "${TMP}/bad_rwp.yaml" "${bad_paper}")
run_tandem(bad_config 2 ARGS --config "${TMP}/bad_rwp.yaml" check
           STDERR "R_wp" "bad_rwp.yaml:" "paths.R_wp must be in [0.01, 10], got -1")
run_tandem(bad_config_world 2 ARGS --config "${TMP}/bad_rwp.yaml" world --export "${TMP}/never.xml" STDERR "R_wp")
if(EXISTS "${TMP}/never.xml")
  message(SEND_ERROR "[bad_config_world] wrote ${TMP}/never.xml despite the bad config")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(missing_config 2 ARGS --config "${TMP}/no_such_config.yaml" check)

# ---- bad flags ---------------------------------------------------------------------------------------------
run_tandem(unknown_flag 2 ARGS check --no-such-flag)
run_tandem(unknown_top_flag 2 ARGS --no-such-flag check)
run_tandem(no_subcommand 2 ARGS)
run_tandem(unknown_subcommand 2 ARGS frobnicate STDERR "unknown subcommand 'frobnicate'" "the verbs are check, world")
run_tandem(unknown_subcommand_after_config 2 ARGS --config configs/ours.yaml frobnicate
           STDERR "unknown subcommand 'frobnicate'" "train")
run_tandem(rollout_without_scenario 2 ARGS rollout)
run_tandem(bad_flag_value 2 ARGS bench env --envs 0 --steps 2 --memory-envs 0)
run_tandem(help 0 ARGS --help)

# ---- bad scenarios -----------------------------------------------------------------------------------------
run_tandem(missing_scenario 2 ARGS rollout --scenario nope.yaml --out "${TMP}/rollout_missing"
           STDERR "nope.yaml")
file(WRITE "${TMP}/bad_duration.yaml"
     "name: bad\nduration_s: abc\nstart: {x: 0.0, y: 0.0, yaw_deg: 0.0}\nwaypoints: [[3.0, 0.0]]\n")
run_tandem(malformed_scenario 2 ARGS rollout --scenario "${TMP}/bad_duration.yaml" --out "${TMP}/rollout_bad"
           STDERR "duration_s" "bad_duration.yaml:2:")
if(EXISTS "${TMP}/rollout_bad")
  message(SEND_ERROR "[malformed_scenario] created ${TMP}/rollout_bad despite the bad scenario")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(check_malformed_scenario 2 ARGS check "${TMP}/bad_duration.yaml" STDERR "duration_s")
file(WRITE "${TMP}/box_on_start.yaml"
     "name: bad\nduration_s: 10\nstart: {x: 0.0, y: 0.0, yaw_deg: 0.0}\nwaypoints: [[3.0, 0.0]]\nobstacles:\n  - {x: 0.0, y: -1.0, size_x: 1.0, size_y: 1.0, height: 1.0}\n")
run_tandem(check_box_on_start 2 ARGS check "${TMP}/box_on_start.yaml" STDERR "obstacles[0]" "overlaps robot 1")
run_tandem(eval_box_on_start 2 ARGS eval --method scripted --scenario "${TMP}/box_on_start.yaml" --trials 1
           STDERR "overlaps robot 1")

# ---- config overlays and --set -----------------------------------------------------------------------------
run_tandem(check_overlay 0 ARGS --config configs/ours.yaml check STDOUT "configs/ours.yaml: ok")
run_tandem(set_unknown_key 2 ARGS --set rewards.w_99=1 check STDERR "unknown key 'rewards.w_99'")
run_tandem(set_bad_value 2 ARGS --set rewards.alpha=-1 check STDERR "--set rewards.alpha" "rewards.alpha must be in [0, 1000]")

# ---- world export ------------------------------------------------------------------------------------------
run_tandem(world_export 0 ARGS world --export "${TMP}/w.xml")
if(EXISTS "${TMP}/w.xml")
  file(READ "${TMP}/w.xml" world_xml)
  string(FIND "${world_xml}" "<mujoco" pos)
  if(pos EQUAL -1)
    message(SEND_ERROR "[world_export] ${TMP}/w.xml has no <mujoco element")
    math(EXPR failures "${failures} + 1")
  endif()
else()
  message(SEND_ERROR "[world_export] ${TMP}/w.xml was not written")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(world_export_scenario 0 ARGS world --scenario configs/scenarios/boxes.yaml --export "${TMP}/wb.xml")
if(NOT EXISTS "${TMP}/wb.xml")
  message(SEND_ERROR "[world_export_scenario] ${TMP}/wb.xml was not written")
  math(EXPR failures "${failures} + 1")
endif()

# ---- policies: a missing, a corrupt and a good checkpoint -----------------------------------------------------
run_tandem(eval_missing_policy 2 ARGS eval --policy "${TMP}/nope.pt" --scenario configs/scenarios/empty.yaml
           --trials 1 STDERR "nope.pt")
file(WRITE "${TMP}/corrupt.pt" "this is not a libtorch archive")
run_tandem(eval_corrupt_policy 2 ARGS eval --policy "${TMP}/corrupt.pt" --scenario configs/scenarios/empty.yaml
           --trials 1 STDERR "corrupt.pt")
run_tandem(eval_no_policy 2 ARGS eval --scenario configs/scenarios/empty.yaml --trials 1 STDERR "--policy")
run_tandem(eval_shipped_policy 0 ARGS eval --policy models/ppo_centralized.pt --scenario configs/scenarios/empty.yaml
           --trials 2 --duration 5 --json "${TMP}/e.json")
if(NOT EXISTS "${TMP}/e.json")
  message(SEND_ERROR "[eval_shipped_policy] ${TMP}/e.json was not written")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(eval_centralized_policy_as_mappo 2 ARGS eval --method mappo --policy models/ppo_centralized.pt
           --scenario configs/scenarios/empty.yaml --trials 1 STDERR "ppo_centralized.pt" "actor centralized")
run_tandem(train_unknown_method 2 ARGS train --method ippo --out "${TMP}/never_trained" STDERR "--method")
run_tandem(plot_missing_run 2 ARGS plot "${TMP}/no_such_run" STDERR "log.csv")
run_tandem(plan_bad_map 2 ARGS plan --scenario configs/scenarios/empty.yaml --map global STDERR "--map")
run_tandem(plan_missing_scenario 2 ARGS plan --scenario "${TMP}/none.yaml" STDERR "none.yaml")
run_tandem(plan_empty 0 ARGS plan --scenario configs/scenarios/empty.yaml --samples 100 --out "${TMP}/plan")
if(NOT EXISTS "${TMP}/plan/plan.png" OR NOT EXISTS "${TMP}/plan/plan.json")
  message(SEND_ERROR "[plan_empty] plan.png / plan.json were not written")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(eval_planner 0 ARGS eval --method planner --samples 100 --map full --scenario configs/scenarios/corridor.yaml
           --trials 2 --json "${TMP}/p.json")
file(READ "${TMP}/p.json" planner_json)
if(NOT planner_json MATCHES "\"frequency_hz\"")
  message(SEND_ERROR "[eval_planner] no frequency_hz in ${TMP}/p.json")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(bench_planner_bad_samples 2 ARGS bench planner --samples 0 STDERR "--samples")

# ---- full-body robots ---------------------------------------------------------------------------------------
run_tandem(train_unknown_task 2 ARGS train --task dance --out "${TMP}/never_trained" STDERR "--task")
run_tandem(train_init_and_resume 2 ARGS train --init models/ppo_centralized.pt --resume --out "${TMP}/never_trained"
           STDERR "--init")
run_tandem(bench_locomotion_missing_policy 2 ARGS bench locomotion --policy "${TMP}/none.mlp" STDERR "none.mlp")
run_tandem(sysid_missing_policy 2 ARGS sysid --policy "${TMP}/none.mlp" STDERR "none.mlp")
run_tandem(bench_locomotion_carry_checkpoint 2 ARGS bench locomotion --policy models/ppo_centralized.pt
           STDERR "not a frozen tandem policy")
run_tandem(bench_locomotion 0 ARGS bench locomotion --fall-seconds 0 --json "${TMP}/loco.json" STDOUT "steady-state RMS")
# The seeing locomotion policy: its own config benches it on flat ground (that config's relief curriculum once
# aborted the flat bench), a blind config refuses it by the key that differs.
run_tandem(bench_locomotion_seeing 0 ARGS --config configs/relief_scan.yaml bench locomotion
           --policy models/ablation/locomotion_relief_scan.mlp --fall-seconds 0 STDOUT "steady-state RMS")
run_tandem(bench_locomotion_seeing_blind_config 2 ARGS bench locomotion --policy models/ablation/locomotion_relief_scan.mlp
           STDERR "quadruped.height_scan")
run_tandem(eval_full_body 0 ARGS --config configs/full_body.yaml eval --policy models/ppo_centralized.pt
           --scenario configs/scenarios/empty.yaml --trials 1 --duration 5 STDOUT "success")

# ---- a tiny benchmark --------------------------------------------------------------------------------------
run_tandem(bench_env 0 ARGS bench env --envs 2 --steps 2 --memory-envs 0)
run_tandem(bench_planner 0 ARGS bench planner --samples 100 --repeats 2)

# ---- inputs resolve from the source tree when the working directory lacks them -------------------------------
execute_process(COMMAND "${TANDEM}" check configs/scenarios/boxes.yaml WORKING_DIRECTORY "${TMP}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "configs/scenarios/boxes.yaml: ok")
  message(SEND_ERROR "[resolve_from_elsewhere] rc ${rc}: ${out}${err}")
  math(EXPR failures "${failures} + 1")
endif()

# ---- train refuses to overwrite a run ----------------------------------------------------------------------
file(MAKE_DIRECTORY "${TMP}/old_run")
file(WRITE "${TMP}/old_run/log.csv" "iteration\n1\n")
run_tandem(train_into_existing_run 2 ARGS train --out "${TMP}/old_run" --iterations 1 STDERR "already holds a run" "--force")

# ---- Hostile input: one check per class, each exit 2 naming the key (or flag, or file) --------------------
function(overlay name text)
  file(WRITE "${TMP}/${name}.yaml" "base: ${SRC}/configs/paper.yaml\n${text}\n")
endfunction()
function(scenario name text)
  file(WRITE "${TMP}/${name}.yaml" "name: ${name}\nduration_s: 10\nstart: {x: 0, y: 0}\n${text}\n")
endfunction()
# A value the loader accepts but no physics allows.
overlay(h_bar_length "system: {L: 1e308}")
run_tandem(hostile_bar_length 2 ARGS --config ${TMP}/h_bar_length.yaml check STDERR "system.L must be in [0.5, 10], got 1e308")
overlay(h_bar_mass "system: {bar_mass: 1e-12}")
run_tandem(hostile_bar_mass 2 ARGS --config ${TMP}/h_bar_mass.yaml check STDERR "system.bar_mass must be in")
overlay(h_sub_terrain "terrain: {sub_terrain_size: 1e9}")
run_tandem(hostile_sub_terrain 2 ARGS --config ${TMP}/h_sub_terrain.yaml check STDERR "terrain.sub_terrain_size must be in")
overlay(h_n_p "paths: {n_p: 2000000000}")
run_tandem(hostile_n_p 2 ARGS --config ${TMP}/h_n_p.yaml check STDERR "paths.n_p must be in [2, 100000]")
overlay(h_box_slots "sim: {box_slots: 0}")
run_tandem(hostile_box_slots 2 ARGS --config ${TMP}/h_box_slots.yaml check STDERR "sim.box_slots must be in [1, 256], got 0")
overlay(h_dt "sim: {dt: 1e-9}")
run_tandem(hostile_dt 2 ARGS --config ${TMP}/h_dt.yaml check STDERR "sim.dt must be in")
# Coordinates far away.
scenario(h_far_wp "waypoints: [[10000000, 0]]")
run_tandem(hostile_far_waypoint 2 ARGS check ${TMP}/h_far_wp.yaml STDERR "waypoints[0][0] must be in [-100, 100], got 10000000")
scenario(h_huge_wp "waypoints: [[1e308, 0]]")
run_tandem(hostile_huge_waypoint 2 ARGS eval --method scripted --trials 1 --scenario ${TMP}/h_huge_wp.yaml
           STDERR "waypoints[0][0] must be in [-100, 100], got 1e308")
# Geometry that makes no sense.
scenario(h_start_in_box "waypoints: [[5, 0]]\nobstacles:\n  - {x: 0, y: 1, size_x: 1, size_y: 1, height: 1}")
run_tandem(hostile_start_in_box 2 ARGS rollout --method scripted --scenario ${TMP}/h_start_in_box.yaml --out ${TMP}/r
           STDERR "obstacles[0]" "overlaps robot 2 at the start pose")
scenario(h_long_bar "bar_length: 8\nwaypoints: [[5, 0]]")
run_tandem(hostile_bar_beyond_near_field 2 ARGS check ${TMP}/h_long_bar.yaml STDERR "bar_length 8 m" "sim.near_field_radius")
overlay(h_near_field "sim: {near_field_radius: 1.0}")
run_tandem(hostile_near_field 2 ARGS --config ${TMP}/h_near_field.yaml check STDERR "sim.near_field_radius must cover the system")
scenario(h_teleport "waypoints: [[5, 0]]\nmoving_obstacles:\n  - size_x: 1\n    size_y: 1\n    height: 1\n    keyframes:\n      - {t: 0, x: 5, y: 5}\n      - {t: 0.001, x: 90, y: 5}")
run_tandem(hostile_keyframes 2 ARGS check ${TMP}/h_teleport.yaml STDERR "keyframes[1].t makes the box move at")
# Unbounded work.
scenario(h_region "waypoints: [[5, 0]]\nrandom_obstacles: {density: 0.3, seed: 1, region: [-1000000, -1000000, 1000000, 1000000], size: [1, 1.5], height: 1}")
run_tandem(hostile_region 2 ARGS check ${TMP}/h_region.yaml STDERR "random_obstacles.region[0] must be in [-100, 100]")
scenario(h_dense "waypoints: [[5, 0]]\nrandom_obstacles: {density: 0.6, seed: 1, region: [-100, -100, 100, 100], size: [0.2, 0.3], height: 1}")
run_tandem(hostile_obstacle_budget 2 ARGS check ${TMP}/h_dense.yaml STDERR "random_obstacles.density asks for up to")
overlay(h_rollout "num_envs: 65536\nppo: {num_steps_per_env: 10000}")
run_tandem(hostile_rollout_budget 2 ARGS --config ${TMP}/h_rollout.yaml check STDERR "num_envs gives 65536 x 10000")
# Flags.
run_tandem(hostile_duration_nan 2 ARGS eval --method scripted --scenario configs/scenarios/boxes.yaml --duration nan
           STDERR "--duration: must be a finite number")
run_tandem(hostile_bar_length_nan 2 ARGS eval --method scripted --scenario configs/scenarios/boxes.yaml --bar-length nan
           STDERR "--bar-length: must be a finite number")
run_tandem(hostile_bar_length_flag 2 ARGS eval --method scripted --scenario configs/scenarios/boxes.yaml --bar-length 1e308
           STDERR "--bar-length: must be in [0.5, 10], got 1e308")
run_tandem(hostile_seed 2 ARGS rollout --method scripted --scenario configs/scenarios/boxes.yaml --seed -1
           STDERR "--seed: must be in [0, 2147483647], got -1")
run_tandem(hostile_rollout_route 2 ARGS rollout --method scripted --scenario configs/scenarios/boxes.yaml --route bogus
           STDERR "--route: bogus not in {none,global,explored}")
run_tandem(rollout_route 0 ARGS rollout --method scripted --scenario configs/scenarios/boxes.yaml --route global
           --duration 5 --out "${TMP}/rollout_route")
# Writes.
if(EXISTS /dev/full)
  run_tandem(hostile_json_full 2 ARGS eval --method scripted --scenario configs/scenarios/empty.yaml --trials 1 --duration 1
             --json /dev/full STDERR "cannot write '/dev/full': No space left on device")
  run_tandem(hostile_export_full 2 ARGS world --export /dev/full STDERR "cannot write '/dev/full'")
endif()
# Checkpoints: 4,000 overwritten payload bytes are refused by the digest.
file(COPY_FILE "${SRC}/models/ppo_centralized.pt" "${TMP}/corrupt.pt")
execute_process(COMMAND dd if=/dev/zero of=${TMP}/corrupt.pt bs=1 seek=900000 count=4000 conv=notrunc
                OUTPUT_QUIET ERROR_QUIET)
run_tandem(hostile_corrupt_checkpoint 2 ARGS eval --method ppo --policy ${TMP}/corrupt.pt --scenario configs/scenarios/boxes.yaml
           --trials 1 STDERR "is corrupted: payload digest")


# tandem render: bad flags and missing inputs exit 2 before any rollout; a short replay renders (exit 0).
run_tandem(render_no_source 2 ARGS render --out ${TMP}/v.mp4 STDERR "exactly one of --scenario FILE")
run_tandem(render_two_sources 2 ARGS render --scenario configs/scenarios/empty.yaml --replay ${TMP} --out ${TMP}/v.mp4
           STDERR "exactly one of --scenario FILE")
run_tandem(render_bad_fps 2 ARGS render --scenario configs/scenarios/empty.yaml --fps 0 --out ${TMP}/v.mp4
           STDERR "--fps: must be in [1, 240], got 0")
run_tandem(render_nan_fps 2 ARGS render --scenario configs/scenarios/empty.yaml --fps nan --out ${TMP}/v.mp4
           STDERR "--fps: must be a finite number")
run_tandem(render_bad_width 2 ARGS render --scenario configs/scenarios/empty.yaml --width 8 --out ${TMP}/v.mp4
           STDERR "--width: must be in [16, 3840], got 8")
run_tandem(render_no_out 2 ARGS render --scenario configs/scenarios/empty.yaml STDERR "--out is required")
run_tandem(render_bad_extension 2 ARGS render --scenario configs/scenarios/empty.yaml --out ${TMP}/v.gif
           STDERR "must end in .mp4, .mkv, .mov or .avi")
run_tandem(render_no_out_dir 2 ARGS render --scenario configs/scenarios/empty.yaml --out ${TMP}/no/such/v.mp4
           STDERR "no directory")
run_tandem(render_no_replay 2 ARGS render --replay ${TMP}/no_replay --out ${TMP}/v.mp4 STDERR "holds no replay.json")
run_tandem(render_no_ffmpeg 2 LAUNCHER ${CMAKE_COMMAND} -E env PATH=/nonexistent TIMEOUT 60
           ARGS render --scenario configs/scenarios/empty.yaml --out ${TMP}/v.mp4 STDERR "ffmpeg is not on PATH")
run_tandem(render_rollout_replay 0 ARGS rollout --scenario configs/scenarios/boxes.yaml --duration 1 --out ${TMP}/replay
           STDOUT "replay.json")
run_tandem(render_replay 0 ARGS render --replay ${TMP}/replay --width 64 --height 48 --fps 5 --out ${TMP}/replay/v.mp4
           STDOUT "5 frames of 64x48")
if(NOT EXISTS ${TMP}/replay/v.mp4)
  message(SEND_ERROR "[render_replay] wrote no ${TMP}/replay/v.mp4")
  math(EXPR failures "${failures} + 1")
endif()

# ---- the deploy pipeline: eval --perception / --latency-ms, export -------------------------------------------------
run_tandem(eval_bad_perception 2 ARGS eval --policy models/ppo_centralized.pt --scenario configs/scenarios/empty.yaml
           --trials 1 --perception lidar STDERR "lidar")
run_tandem(eval_negative_latency 2 ARGS eval --policy models/ppo_centralized.pt --scenario configs/scenarios/empty.yaml
           --trials 1 --perception onboard --latency-ms -5 STDERR "-5")
run_tandem(eval_nan_latency 2 ARGS eval --policy models/ppo_centralized.pt --scenario configs/scenarios/empty.yaml
           --trials 1 --perception onboard --latency-ms nan STDERR "nan")
run_tandem(eval_latency_without_perception 2 ARGS eval --policy models/ppo_centralized.pt
           --scenario configs/scenarios/empty.yaml --trials 1 --latency-ms 50 STDERR "--perception")
run_tandem(eval_planner_perception 2 ARGS eval --method planner --scenario configs/scenarios/empty.yaml --trials 1
           --perception onboard STDERR "planner")
run_tandem(eval_onboard 0 ARGS eval --policy models/ppo_centralized.pt --scenario configs/scenarios/empty.yaml
           --trials 1 --duration 2 --perception onboard --latency-ms 100 --json "${TMP}/onboard.json")
if(EXISTS "${TMP}/onboard.json")
  file(READ "${TMP}/onboard.json" onboard_json)
  if(NOT onboard_json MATCHES "\"perception\": \"onboard\"" OR NOT onboard_json MATCHES "\"latency_ms\": 100")
    message(SEND_ERROR "[eval_onboard] the JSON lacks the perception mode or the latency")
    math(EXPR failures "${failures} + 1")
  endif()
else()
  message(SEND_ERROR "[eval_onboard] ${TMP}/onboard.json was not written")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(export_mappo 2 ARGS export --policy models/mappo.pt --out "${TMP}/m.mlp" STDERR "tandem: error")

# Data-parallel training and sweeps: bad launches are user errors.
run_tandem(launch_no_verb 2 ARGS launch --nproc 2 STDERR "name the verb")
run_tandem(launch_bad_node_rank 2 ARGS launch --nnodes 2 --node-rank 2 --master-port 29500 -- train --out "${TMP}/l"
           STDERR "--node-rank 2")
run_tandem(sweep_bad_seed 2 ARGS sweep --seeds 1,x --out "${TMP}/s" -- train STDERR "'x' is not a seed")
run_tandem(sweep_out_twice 2 ARGS sweep --seeds 1 --out "${TMP}/s" -- train --out "${TMP}/t" STDERR "--out goes")
run_tandem(train_distributed_without_env 2 ARGS train --distributed --out "${TMP}/d" STDERR "WORLD_SIZE is not set")

# report --runs: two one-iteration runs of the tiny config through sweep, then their spread.
set(tiny --config tests/train/tiny_distributed.yaml)
run_tandem(sweep_tiny 0 ARGS ${tiny} sweep --seeds 1,2 --parallel 2 --out "${TMP}/sw" -- train --iterations 1
           STDOUT "(log ${TMP}/sw/seed_2.log)" "tandem report --runs ${TMP}/sw/seed_1 ${TMP}/sw/seed_2")
file(READ "${TMP}/sw/seed_2.log" seed2_log)
string(FIND "${seed2_log}" "done: 1 iterations" at)
if(at EQUAL -1)
  message(SEND_ERROR "[sweep_tiny] ${TMP}/sw/seed_2.log lacks 'done: 1 iterations':\n${seed2_log}")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(sweep_seed_fails 2 ARGS ${tiny} sweep --seeds 3,4,5 --parallel 2 --out "${TMP}/swf" -- train --iterations 1
           --method nope STDERR "failed with exit code 2; stopping the sweep")
run_tandem(report_runs 0 ARGS ${tiny} report --runs "${TMP}/sw/seed_1" "${TMP}/sw/seed_2" --trials 1
           --no-generalization --out "${TMP}/rr" STDOUT "run 2: ${TMP}/sw/seed_2" "SR [%] mean ± std" "| boxes | 1 |"
           "wrote ${TMP}/rr/runs.md")
run_tandem(report_runs_checkpoint 0 ARGS ${tiny} report --runs "${TMP}/sw/seed_1" --checkpoint 1 --trials 1
           --no-generalization --out "${TMP}/rr1" STDOUT "seed_1/model_1.pt")
run_tandem(report_runs_missing 2 ARGS report --runs "${TMP}/nope" STDERR "'${TMP}/nope' is not a directory")
run_tandem(report_runs_not_a_run 2 ARGS report --runs configs STDERR "run 'configs' has no latest.pt")
run_tandem(report_runs_no_such_checkpoint 2 ARGS ${tiny} report --runs "${TMP}/sw/seed_1" --checkpoint 7
           STDERR "has no model_7.pt")
run_tandem(report_runs_with_policy 2 ARGS report --runs "${TMP}/sw/seed_1" --policy models/ppo_centralized.pt
           STDERR "neither --policy nor --mappo")
run_tandem(report_checkpoint_without_runs 2 ARGS report --checkpoint 3 STDERR "give --runs")
run_tandem(report_runs_other_observation 2 ARGS --set observation.h_res=0.4 report --runs "${TMP}/sw/seed_1"
           STDERR "observes 313 entries")
file(WRITE "${TMP}/badmeta/latest.pt" "x")
file(WRITE "${TMP}/badmeta/meta.json" "{\"method\": 3}")
run_tandem(report_runs_bad_meta 2 ARGS report --runs "${TMP}/badmeta" STDERR "method must be \"ppo\" or \"mappo\", got 3")

# ---- what a newcomer meets first ---------------------------------------------------------------------------
# A misspelt scenario key is named as unknown (with the nearest key), not reported as the real key missing.
file(WRITE "${TMP}/misspelt.yaml" "name: misspelt\nduration_s: 70\nstart: {x: 0, y: 0}\nwaypoint: [[3, 0]]\n")
run_tandem(scenario_misspelt_key 2 ARGS check "${TMP}/misspelt.yaml"
           STDERR "misspelt.yaml:4: unknown key 'waypoint' (did you mean 'waypoints'?)")
# A sweep's runs record a command that runs again: the program as typed, not /proc/self/exe.
file(READ "${TMP}/sw/seed_1/meta.json" seed1_meta)
string(FIND "${seed1_meta}" "\"command\": \"${TANDEM} --config" at)
string(FIND "${seed1_meta}" "/proc/self/exe" proc)
if(at EQUAL -1 OR NOT proc EQUAL -1)
  message(SEND_ERROR "[sweep_meta_command] ${TMP}/sw/seed_1/meta.json does not record '${TANDEM} --config ...':\n"
                     "${seed1_meta}")
  math(EXPR failures "${failures} + 1")
endif()
# The progress line labels its figures and prints "--" for the episode figures until an episode has ended (the
# tiny run's single iteration ends none).
if(NOT seed2_log MATCHES "episodes +0 \\| return +-- \\| success +-- \\| level +[0-9.]+ \\| ep length +-- \\| reward terms")
  message(SEND_ERROR "[train_progress_line] ${TMP}/sw/seed_2.log lacks the labelled line with '--':\n${seed2_log}")
  math(EXPR failures "${failures} + 1")
endif()
# plot draws a shipped run's log (models/NAME.log.csv), or every log of a directory of them.
run_tandem(plot_model_log 0 ARGS plot models/ppo_centralized.log.csv --out "${TMP}/plots"
           STDOUT "wrote ${TMP}/plots/ppo_centralized.learning_curves.png")
run_tandem(plot_models 0 ARGS plot models --out "${TMP}/plots_all"
           STDOUT "wrote ${TMP}/plots_all/mappo.learning_curves.svg" "wrote ${TMP}/plots_all/ppo_centralized.learning")
run_tandem(plot_dir_without_logs 2 ARGS plot configs STDERR "holds no log.csv and no NAME.log.csv")

# ---- export --format onnx (docs/onnx.md; ONNX Runtime itself checks the graphs in the onnx_runtime test) -------
set(X "${TMP}/onnx_export")
function(export_left_nothing name path)
  if(EXISTS "${path}" OR EXISTS "${path}.tmp")
    message(SEND_ERROR "[${name}] left ${path} behind")
    math(EXPR n "${failures} + 1")
    set(failures ${n} PARENT_SCOPE)
  endif()
endfunction()
file(MAKE_DIRECTORY "${X}")
run_tandem(export_onnx_ppo 0 ARGS --config configs/ours.yaml export --policy models/ppo_centralized.pt --format onnx
           --out "${X}/ppo.onnx" STDOUT "centralized PPO policy, 'obs' [batch, 313] -> 'actions' [batch, 6]")
run_tandem(export_onnx_by_extension 0 ARGS --config configs/ours.yaml export --policy models/mappo.pt
           --out "${X}/mappo.onnx" STDOUT "decentralized MAPPO policy")
run_tandem(export_onnx_locomotion_mlp 0 ARGS export --policy models/locomotion.mlp --out "${X}/loco.onnx"
           STDOUT "locomotion policy, 'obs' [batch, 60] -> 'actions' [batch, 16]")
run_tandem(export_mlp_still_default 0 ARGS export --policy models/ppo_centralized.pt --out "${X}/ppo.mlp"
           STDOUT "313 observations -> 6 actions")
run_tandem(export_unknown_format 2 ARGS export --policy models/ppo_centralized.pt --format tflite
           --out "${X}/f.onnx" STDERR "--format: tflite not in {mlp,onnx}")
export_left_nothing(export_unknown_format "${X}/f.onnx")
run_tandem(export_not_a_policy 2 ARGS export --policy configs/paper.yaml --format onnx --out "${X}/n.onnx"
           STDERR "not a tandem checkpoint")
export_left_nothing(export_not_a_policy "${X}/n.onnx")
file(WRITE "${X}/fake.mlp" "not a policy")
run_tandem(export_not_a_frozen_policy 2 ARGS export --policy "${X}/fake.mlp" --out "${X}/n2.onnx"
           STDERR "is not a frozen tandem policy")
export_left_nothing(export_not_a_frozen_policy "${X}/n2.onnx")
run_tandem(export_other_layout 2 ARGS --set observation.h_res=0.25 export --policy models/ppo_centralized.pt
           --format onnx --out "${X}/l.onnx" STDERR "is none of the policies this config exports" "layout_id")
export_left_nothing(export_other_layout "${X}/l.onnx")
run_tandem(export_mlp_other_layout 2 ARGS --set observation.h_res=0.25 export --policy "${X}/ppo.mlp"
           --out "${X}/l2.onnx" STDERR "pass the config it was trained with")
run_tandem(export_mappo_as_mlp 2 ARGS export --policy models/mappo.pt --format mlp --out "${X}/m.mlp"
           STDERR "export it with --format onnx")
export_left_nothing(export_mappo_as_mlp "${X}/m.mlp")
run_tandem(export_onnx_unwritable 2 ARGS export --policy models/ppo_centralized.pt --format onnx
           --out "${X}/no_dir/p.onnx" STDERR "cannot write '${X}/no_dir/p.onnx'")
export_left_nothing(export_onnx_unwritable "${X}/no_dir")
run_tandem(export_onnx_to_directory 2 ARGS export --policy models/ppo_centralized.pt --format onnx --out "${X}"
           STDERR "cannot write '${X}'")
export_left_nothing(export_onnx_to_directory "${X}.tmp")
if(EXISTS /dev/full)
  run_tandem(export_onnx_full 2 ARGS export --policy models/ppo_centralized.pt --format onnx --out /dev/full
             STDERR "cannot write '/dev/full'")
endif()

# ---- Hostile input, files, paths and text: one check per class (docs/hostile_input.md) -------------------------
# A user's path is opened only when it is a regular file within its size limit: links that loop, names over 255
# bytes, FIFOs and devices are refused at once (a FIFO is never opened, so nothing blocks), naming the path.
# run_tandem_within(<name> <seconds> <expected> ARGS <args...> [STDERR <substring>...]): run_tandem in a time limit.
# The limit enforced is 6x `seconds`: ctest runs this beside the other tests on 2 cores, where a one-second refusal
# can take several; a FIFO that blocks or an unbounded read still runs past it, and the exit code and message are
# checked whatever the time (scripts/hostile/*.sh time each case alone against the stated limit).
function(run_tandem_within name seconds expected)
  cmake_parse_arguments(PARSE_ARGV 3 RT "" "" "ARGS;STDERR")
  math(EXPR limit "${seconds} * 6")
  run_tandem(${name} ${expected} TIMEOUT ${limit} ARGS ${RT_ARGS} STDERR ${RT_STDERR})
  set(failures ${failures} PARENT_SCOPE)
endfunction()
# expect_absent(<name> <path>): the failed verb left nothing at <path>.
function(expect_absent name path)
  if(EXISTS "${path}" OR IS_SYMLINK "${path}")
    message(SEND_ERROR "[${name}] left ${path} behind")
    math(EXPR n "${failures} + 1")
    set(failures ${n} PARENT_SCOPE)
  endif()
endfunction()

set(H "${TMP}/hostile_files")
file(MAKE_DIRECTORY "${H}")
set(scenario configs/scenarios/empty.yaml)
file(CREATE_LINK "loop.yaml" "${H}/loop.yaml" SYMBOLIC)
file(CREATE_LINK "loop.pt" "${H}/loop.pt" SYMBOLIC)
file(CREATE_LINK "loop.mlp" "${H}/loop.mlp" SYMBOLIC)
file(CREATE_LINK "loop" "${H}/loop" SYMBOLIC)
string(REPEAT "n" 300 long)
set(long "${H}/${long}")
execute_process(COMMAND mkfifo "${H}/fifo.yaml" "${H}/fifo.pt" "${H}/fifo.mlp" "${H}/fifo.csv")
file(CREATE_LINK /dev/zero "${H}/zero.mlp" SYMBOLIC)
# Symbolic link loops and names over 255 bytes, for every flag that names an input.
run_tandem_within(path_loop_config 10 2 ARGS --config ${H}/loop.yaml check
                  STDERR "cannot read '${H}/loop.yaml': is a symbolic link loop")
run_tandem_within(path_long_config 10 2 ARGS --config ${long}.yaml check STDERR "${long}.yaml" "name is too long")
run_tandem_within(path_loop_scenario 10 2 ARGS check ${H}/loop.yaml STDERR "'${H}/loop.yaml': is a symbolic link loop")
run_tandem_within(path_long_scenario 10 2 ARGS check ${long}.yaml STDERR "name is too long")
run_tandem_within(path_loop_policy 10 2 ARGS eval --policy ${H}/loop.pt --scenario ${scenario} --trials 1
                  STDERR "cannot read checkpoint '${H}/loop.pt': is a symbolic link loop")
run_tandem_within(path_long_policy 10 2 ARGS eval --policy ${long}.pt --scenario ${scenario} --trials 1
                  STDERR "name is too long")
run_tandem_within(path_loop_runs 10 2 ARGS report --runs ${H}/loop STDERR "report --runs '${H}/loop': is a symbolic link loop")
run_tandem_within(path_long_runs 10 2 ARGS report --runs ${long} STDERR "name is too long")
run_tandem_within(path_loop_bench_policy 10 2 ARGS bench locomotion --policy ${H}/loop.mlp
                  STDERR "'${H}/loop.mlp': is a symbolic link loop")
run_tandem_within(path_long_bench_policy 10 2 ARGS bench locomotion --policy ${long}.mlp STDERR "name is too long")
run_tandem_within(path_loop_out 10 2 ARGS rollout --scenario ${scenario} --duration 1 --out ${H}/loop
                  STDERR "${H}/loop" "Too many levels of symbolic links")
run_tandem_within(path_long_out 10 2 ARGS train --out ${long} --iterations 1 STDERR "File name too long")
expect_absent(path_long_out "${long}")
# Text that is not UTF-8: refused where it is read (a scenario's name, an argument), before anything is written.
string(ASCII 233 255 latin1)
file(READ "${SRC}/${scenario}" empty_yaml)
string(REGEX REPLACE "\nname: [^\n]*" "\nname: \"ab${latin1}\"" latin1_yaml "${empty_yaml}")
file(WRITE "${H}/latin1_name.yaml" "${latin1_yaml}")
run_tandem_within(utf8_scenario_name 20 2 ARGS eval --method scripted --scenario ${H}/latin1_name.yaml --trials 1
                  --duration 1 --json STDERR "latin1_name.yaml:" "name must be UTF-8 text, got byte 0xE9 at offset 2")
string(REGEX REPLACE "\nname: [^\n]*" "\nname: up\nclass: ../../outside" up_yaml "${empty_yaml}")
file(WRITE "${H}/class_path.yaml" "${up_yaml}")
run_tandem_within(scenario_class_is_a_name 10 2 ARGS check ${H}/class_path.yaml
                  STDERR "class must be a name of at most 64 letters" "'../../outside'")
string(ASCII 255 ff)
run_tandem_within(utf8_train_out 20 2 ARGS train --out "${H}/${ff}" --iterations 1
                  STDERR "is not UTF-8 text" "${H}/\\xFF")
expect_absent(utf8_train_out "${H}/${ff}")
run_tandem_within(utf8_render_json 20 2 ARGS render --scenario ${scenario} --seconds 1 --out "${H}/${ff}.mp4" --json
                  STDERR "is not UTF-8 text")
expect_absent(utf8_render_json "${H}/${ff}.mp4")
# train --force over a run whose log.csv is a directory holding a file: refused, naming it.
file(WRITE "${H}/run/log.csv/keep.txt" "not a run file")
run_tandem_within(force_log_directory 60 2 ARGS ${tiny} train --out ${H}/run --force --iterations 1
                  STDERR "${H}/run/log.csv")
if(NOT EXISTS "${H}/run/log.csv/keep.txt")
  message(SEND_ERROR "[force_log_directory] removed ${H}/run/log.csv/keep.txt")
  math(EXPR failures "${failures} + 1")
endif()
# A recorded replay whose world.xml is not XML, or names a file: a user's error naming the file.
file(MAKE_DIRECTORY "${H}/bad_world" "${H}/file_world" "${H}/fifo_replay")
file(COPY_FILE "${TMP}/replay/replay.json" "${H}/bad_world/replay.json")
file(COPY_FILE "${TMP}/replay/replay.json" "${H}/file_world/replay.json")
file(READ "${TMP}/replay/world.xml" world_xml)
string(SUBSTRING "${world_xml}" 0 400 cut_xml)
file(WRITE "${H}/bad_world/world.xml" "${cut_xml}")
string(REPLACE "<compiler " "<include file=\"/dev/zero\"/><compiler " file_xml "${world_xml}")
file(WRITE "${H}/file_world/world.xml" "${file_xml}")
run_tandem_within(replay_unterminated_xml 20 2 ARGS render --replay ${H}/bad_world --out ${H}/bad_world/v.mp4
                  STDERR "'${H}/bad_world/world.xml' does not compile as MuJoCo XML")
expect_absent(replay_unterminated_xml "${H}/bad_world/v.mp4")
run_tandem_within(replay_names_a_file 20 2 ARGS render --replay ${H}/file_world --out ${H}/file_world/v.mp4
                  STDERR "world.xml' is not a tandem world: its attribute 'file' names a file")
# Unbounded reads: a device or a huge file is refused from its kind or size, before a byte is read.
file(WRITE "${H}/base_zero.yaml" "base: /dev/zero\n")
run_tandem_within(base_dev_zero 5 2 ARGS --config ${H}/base_zero.yaml check
                  STDERR "base_zero.yaml:1: base: cannot read '/dev/zero': is a character device")
file(WRITE "${H}/huge.yaml" "a: 1\n")
execute_process(COMMAND truncate -s 50M "${H}/huge.yaml")
file(WRITE "${H}/base_huge.yaml" "base: huge.yaml\n")
run_tandem_within(base_50mb 5 2 ARGS --config ${H}/base_huge.yaml check
                  STDERR "is 52428800 bytes, more than the 4 MiB allowed for a YAML config or scenario")
run_tandem_within(mlp_dev_zero 5 2 ARGS bench locomotion --policy ${H}/zero.mlp
                  STDERR "cannot read '${H}/zero.mlp': is a character device, not a regular file")
# FIFOs: every reader refuses one at once.
run_tandem_within(fifo_config 10 2 ARGS --config ${H}/fifo.yaml check STDERR "'${H}/fifo.yaml': is a FIFO")
run_tandem_within(fifo_scenario 10 2 ARGS check ${H}/fifo.yaml STDERR "'${H}/fifo.yaml': is a FIFO")
file(WRITE "${H}/base_fifo.yaml" "base: fifo.yaml\n")
run_tandem_within(fifo_base 10 2 ARGS --config ${H}/base_fifo.yaml check STDERR "base: cannot read" "is a FIFO")
run_tandem_within(fifo_checkpoint 10 2 ARGS eval --policy ${H}/fifo.pt --scenario ${scenario} --trials 1
                  STDERR "'${H}/fifo.pt': is a FIFO")
run_tandem_within(fifo_mlp 10 2 ARGS bench locomotion --policy ${H}/fifo.mlp STDERR "'${H}/fifo.mlp': is a FIFO")
execute_process(COMMAND mkfifo "${H}/fifo_replay/replay.json")
run_tandem_within(fifo_replay 10 2 ARGS render --replay ${H}/fifo_replay --out ${H}/v.mp4
                  STDERR "'${H}/fifo_replay/replay.json': is a FIFO")
run_tandem_within(fifo_log 10 2 ARGS plot ${H}/fifo.csv STDERR "${H}/fifo.csv")
file(MAKE_DIRECTORY "${H}/fifo_meta")
file(WRITE "${H}/fifo_meta/latest.pt" "x")
execute_process(COMMAND mkfifo "${H}/fifo_meta/meta.json")
run_tandem_within(fifo_run_meta 10 2 ARGS report --runs ${H}/fifo_meta STDERR "'${H}/fifo_meta/meta.json': is a FIFO")

# ---- Hostile input, values, budgets and runs: one check per class (docs/hostile_input.md) ------------------
# expect_absent (above): a refused verb must leave nothing at a path.
# Memory asked for up front (only where the request cannot fit: on a machine with 50 GB free it might).
file(STRINGS /proc/meminfo mem_available REGEX "^MemAvailable:")
string(REGEX MATCH "[0-9]+" mem_available_kb "${mem_available}")
if(mem_available_kb AND mem_available_kb LESS 50000000)
  run_tandem(values_memory_train 2 ARGS --set num_envs=65536 --set ppo.num_steps_per_env=4 train --out ${TMP}/v_mem
             --iterations 1 STDERR "num_envs = 65536 envs needs about" "GiB this machine has available")
  expect_absent(values_memory_train ${TMP}/v_mem)
  run_tandem(values_memory_bench 2 ARGS bench env --memory-envs 65536 --envs 2 --steps 2 STDERR "--memory-envs 65536 needs")
  run_tandem(values_memory_eval 2 ARGS eval --method scripted --scenario configs/scenarios/boxes.yaml --trials 100000
             STDERR "100000 trials of 70 s (--trials, duration_s) needs about")
endif()
# A loop driven by a user number: bounded up front.
run_tandem(values_snapshot_every 2 ARGS rollout --scenario configs/scenarios/empty.yaml --snapshot-every 1e-12
           --out ${TMP}/v_snap STDERR "--snapshot-every 1e-12 draws 7e+13 footprints" "more than the 1000")
expect_absent(values_snapshot_every ${TMP}/v_snap)
# A documented maximum of samples finishes within the plan's time budget.
run_tandem(values_plan_samples 0 ARGS --set planner.plan_timeout_s=0.2 plan --scenario configs/scenarios/empty.yaml
           --samples 1000000 --out ${TMP}/v_plan STDOUT "planner_local_1000000" "wrote")
# And a trial stops planning at planner.trial_plan_budget_s.
run_tandem(values_plan_budget 0 ARGS --set planner.plan_timeout_s=0.2 --set planner.trial_plan_budget_s=0.5 plan
           --scenario configs/scenarios/boxes.yaml --samples 1000000 --out ${TMP}/v_plan_budget
           STDOUT "plan_budget after")
# The route over what the trial has seen; a column of the benchmark report only.
run_tandem(eval_route_explored 0 ARGS eval --method scripted --scenario configs/scenarios/boxes.yaml --trials 1
           --route explored STDOUT "route explored:")
run_tandem(report_explored_route_alone 2 ARGS report --explored-route STDERR "go with --benchmark")
# Duplicate keys, in an overlay as in a base file; --set once per key.
overlay(v_dup_l "system:\n  L: 2.5\n  L: 3.0")
run_tandem(values_overlay_duplicate 2 ARGS --config ${TMP}/v_dup_l.yaml check STDERR "v_dup_l.yaml:4: duplicate key 'system.L'")
overlay(v_dup_map "system:\n  L: 2.5\nsystem:\n  bar_mass: 3")
run_tandem(values_overlay_duplicate_map 2 ARGS --config ${TMP}/v_dup_map.yaml check STDERR "v_dup_map.yaml:4: duplicate key 'system'")
run_tandem(values_set_twice 2 ARGS --set system.L=2.5 --set system.L=3 check STDERR "system.L is set twice")
# Meaningless values.
scenario(v_tiny_box "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 1e-300, size_y: 1, height: 1}")
run_tandem(values_tiny_box 2 ARGS world --scenario ${TMP}/v_tiny_box.yaml --export ${TMP}/v_tiny.xml
           STDERR "obstacles[0].size_x must be in [0.05, 50], got 1e-300")
expect_absent(values_tiny_box ${TMP}/v_tiny.xml)
scenario(v_flat_box "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 1, size_y: 1, height: 1e-300}")
run_tandem(values_flat_box 2 ARGS check ${TMP}/v_flat_box.yaml STDERR "obstacles[0].height must be in [0.05, 10]")
file(WRITE "${TMP}/v_short.yaml" "name: short\nduration_s: 1e-9\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n")
run_tandem(values_short_scenario 2 ARGS check ${TMP}/v_short.yaml STDERR "v_short.yaml:2: duration_s must be in [1, 1800], got 1e-9")
run_tandem(values_short_eval 2 ARGS eval --method scripted --scenario configs/scenarios/empty.yaml --duration 1e-9
           STDERR "--duration: must be in [1, 1800], got 1e-9")
# An empty argument does not survive a CMake list: through sh.
run_tandem(values_sweep_no_seeds 2 LAUNCHER sh -c "\"$0\" sweep --seeds '' --out \"$1\" -- train" TIMEOUT 60
           ARGS "${TMP}/v_sw" STDERR "--seeds is empty")
expect_absent(values_sweep_no_seeds ${TMP}/v_sw)
overlay(v_quoted_bool "observation:\n  motion:\n    enabled: \"yes\"")
run_tandem(values_quoted_bool 2 ARGS --config ${TMP}/v_quoted_bool.yaml check
           STDERR "observation.motion.enabled must be true or false, got the quoted string 'yes'")
overlay(v_octal "seed: 010")
run_tandem(values_octal 2 ARGS --config ${TMP}/v_octal.yaml check STDERR "seed must be an integer, got '010'")
# report --runs pools one recipe only: the sweep's two seeds are one, a MAPPO run or another config is not.
file(COPY "${TMP}/sw/seed_1/" DESTINATION "${TMP}/v_mappo_run")
file(WRITE "${TMP}/v_mappo_run/meta.json" "{\"method\": \"mappo\"}")
run_tandem(values_report_two_methods 2 ARGS ${tiny} report --runs "${TMP}/sw/seed_1" "${TMP}/v_mappo_run" --trials 1
           --out ${TMP}/v_rr STDERR "was trained with ppo" "with mappo")
file(COPY "${TMP}/sw/seed_2/" DESTINATION "${TMP}/v_other_recipe")
file(READ "${TMP}/v_other_recipe/config.yaml" other_recipe)
string(REGEX REPLACE "\n  w_3: [^\n]*" "\n  w_3: -1" other_recipe "${other_recipe}")
file(WRITE "${TMP}/v_other_recipe/config.yaml" "${other_recipe}")
run_tandem(values_report_two_recipes 2 ARGS ${tiny} report --runs "${TMP}/sw/seed_1" "${TMP}/v_other_recipe" --trials 1
           --out ${TMP}/v_rr STDERR "are different recipes" "w_3: -1")
expect_absent(values_report_two_recipes ${TMP}/v_rr)
# A run is not touched before its checks pass; a refused verb leaves nothing behind.
file(WRITE "${TMP}/old_run/meta.json" "{\"method\": \"ppo\", \"mark\": 1}\n")
run_tandem(values_train_existing_run 2 ARGS train --out "${TMP}/old_run" --method mappo --iterations 1
           STDERR "already holds a run")
file(READ "${TMP}/old_run/meta.json" old_meta)
if(NOT old_meta MATCHES "\"mark\": 1")
  message(SEND_ERROR "[values_train_existing_run] the refused run replaced ${TMP}/old_run/meta.json")
  math(EXPR failures "${failures} + 1")
endif()
run_tandem(values_train_missing_init 2 ARGS train --out ${TMP}/v_init --init ${TMP}/no_such.pt --iterations 1
           STDERR "no_such.pt")
expect_absent(values_train_missing_init ${TMP}/v_init)
run_tandem(values_train_init_other_method 2 ARGS train --out ${TMP}/v_init2 --init models/mappo.pt --iterations 1
           STDERR "does not fit this policy")
expect_absent(values_train_init_other_method ${TMP}/v_init2)
run_tandem(values_train_resume_new 2 ARGS train --out ${TMP}/v_resume --resume --iterations 1 STDERR "--resume: no checkpoint")
expect_absent(values_train_resume_new ${TMP}/v_resume)
run_tandem(values_sweep_duplicate_seed 2 ARGS sweep --seeds 1,1 --out ${TMP}/v_sw11 -- train --iterations 1
           STDERR "seed 1 is listed twice")
expect_absent(values_sweep_duplicate_seed ${TMP}/v_sw11)
run_tandem(values_sweep_existing_seed 2 ARGS ${tiny} sweep --seeds 7,1 --out ${TMP}/sw -- train --iterations 1
           STDERR "${TMP}/sw/seed_1 already holds a run")
expect_absent(values_sweep_existing_seed ${TMP}/sw/seed_7)
run_tandem(values_launch_nproc 2 ARGS launch --nproc 1000 -- train --out ${TMP}/v_launch STDERR "--nproc 1000 is more ranks than")
expect_absent(values_launch_nproc ${TMP}/v_launch)
# A --set's errors name the --set.
run_tandem(values_set_empty_part 2 ARGS --set system.=3 check STDERR "--set system.=3: KEY must be dot-separated names")
run_tandem(values_set_section 2 ARGS --set system=3 check STDERR "system is a section, not a value")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} tandem command-line check(s) failed")
endif()
file(REMOVE_RECURSE "${TMP}")
message(STATUS "all tandem command-line checks passed")

