include(GoogleTest)


add_executable(fcomb_host_tests
  cubic_test.cpp
  models_test.cpp
  sources_test.cpp
  paper_claims_test.cpp
  stability_test.cpp
  minimax_test.cpp
  minimax_pp_test.cpp
  error_budget_test.cpp
  pieces_test.cpp
  schlick_forms_test.cpp
  fast_pow_test.cpp
  lobe_forms_test.cpp
  microfacet_test.cpp
)
target_link_libraries(fcomb_host_tests PRIVATE fcomb_analysis GTest::gtest_main)
set_source_files_properties(stability_test.cpp pieces_test.cpp minimax_pp_test.cpp schlick_forms_test.cpp fast_pow_test.cpp lobe_forms_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_compile_definitions(fcomb_host_tests PRIVATE FCOMB_REPORT_BENCH_JSON="${PROJECT_SOURCE_DIR}/report/data/bench.json"
                           FCOMB_REPORT_CONFORM_JSON="${PROJECT_SOURCE_DIR}/report/data/conform.json"
                                                    FCOMB_REPORT_ANALYZE_JSON="${PROJECT_SOURCE_DIR}/report/data/analyze/analyze.json")
gtest_discover_tests(fcomb_host_tests DISCOVERY_TIMEOUT 60)

# Staged outputs: a run's result files appear together or not at all (issue 7).
add_executable(fcomb_output_tests output_files_test.cpp)
target_link_libraries(fcomb_output_tests PRIVATE fcomb_io GTest::gtest_main)
gtest_discover_tests(fcomb_output_tests DISCOVERY_TIMEOUT 60)

# The scenes in assets/ are exactly what their generators in tools/ produce, and structurally valid glTF.
add_test(NAME assets COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/assets/check_assets.py)

# The README's generated tables are what tools/readme_tables.py makes from the committed data under report/data/.
add_test(NAME readme_tables COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/readme_tables.py check)
# The numbers and run facts typed in the docs' prose hold for the committed data (tools/doc_claims.py).
add_test(NAME doc_claims COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/doc_claims.py check)

# Output safety end to end: full disk, inputs, folders, devices, FIFOs, streams, signals (README "Reliability").
add_test(NAME output_safety COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.sh $<TARGET_FILE:fcomb>
                                    ${PROJECT_SOURCE_DIR}/assets)
set_tests_properties(output_safety PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 300)

# tools/device-check.sh on lavapipe (--allow-cpu) and fcomb-core's link promise (no image, glTF, window library).
add_test(NAME device_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/device_check_test.sh ${PROJECT_SOURCE_DIR}
                                   ${PROJECT_BINARY_DIR})
set_tests_properties(device_check PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 600)

# docs/lavapipe-costs.md's formulation table is what the committed benchmark file gives.
add_test(NAME lavapipe_costs_doc COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/formulations_table.py
         ${PROJECT_SOURCE_DIR}/report/data/bench_formulations.json ${PROJECT_SOURCE_DIR}/docs/lavapipe-costs.md --check)

# docs/lavapipe-costs.md's fragment breakdown is what the two committed fragment benchmark runs give.
add_test(NAME lavapipe_fragment_doc COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/formulations_table.py
         ${PROJECT_SOURCE_DIR}/report/data/bench_fragment.json ${PROJECT_SOURCE_DIR}/docs/lavapipe-costs.md
         --block fragment-breakdown --rerun ${PROJECT_SOURCE_DIR}/report/data/bench_fragment_rerun.json --check)

# report/README.md and report/report.json are what `fcomb report` makes from the committed report/data/.
add_test(NAME report_regen COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_regen_test.sh $<TARGET_FILE:fcomb>
                                   ${PROJECT_SOURCE_DIR})
set_tests_properties(report_regen PROPERTIES TIMEOUT 300)

# docs/engine-integration.md's per-pixel cost table is what the committed per-pixel benchmark file gives.
add_test(NAME engine_integration_doc COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/formulations_table.py
         ${PROJECT_SOURCE_DIR}/report/data/bench_per_pixel.json ${PROJECT_SOURCE_DIR}/docs/engine-integration.md
         --block per-pixel --check)

# The benchmark's kernels stay 8 lanes wide on lavapipe: no arithmetic moved into llvmpipe's per-lane store loop
# (shaders/bench/keep_vector.glsl). Read from the JIT code in Mesa's disk cache (tools/lavapipe_jit.py); skipped
# where the device is not llvmpipe or the cache format is another Mesa's. It fails on the kernels without the
# barrier (319 scalar float ops in schlick_u_form; docs/lavapipe-costs.md), and where a kernel's instruction counts
# moved more than 10 % from the committed summary made by the same driver on the same CPU kind (skipped, and said,
# where none of this machine's kind is committed).
add_test(NAME bench_kernels_vector COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/lavapipe_jit.py check
         $<TARGET_FILE:fcomb-core> --kernel schlick_u_form --kernel f_comb --kernel f_comb_minimax_pp --kernel fast_pow --max-scalar 0
         --against ${PROJECT_SOURCE_DIR}/report/data/lavapipe_jit.json)
set_tests_properties(bench_kernels_vector PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan
                     SKIP_RETURN_CODE 77 TIMEOUT 300)

# JIT counts are compared only with committed data of the same driver and CPU kind (tools/lavapipe_jit.py).
add_test(NAME lavapipe_jit_cpu_kinds COMMAND ${FCOMB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/lavapipe_jit_kinds_test.py)

# docs/lavapipe-costs.md's JIT table is what the committed summary (tools/lavapipe_jit.py --json) gives.
add_test(NAME lavapipe_jit_doc COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/lavapipe_jit.py table
         ${PROJECT_SOURCE_DIR}/report/data/lavapipe_jit.json ${PROJECT_SOURCE_DIR}/docs/lavapipe-costs.md --check)

# The renderer's fragment shaders on lavapipe (docs/lavapipe-costs.md, Finding 5): their JIT counts are the
# committed ones (same driver, within 10 %), so the doc's reading of why the cubics cost more in a render holds.
add_test(NAME lavapipe_jit_fragment COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/lavapipe_jit.py fragment
         $<TARGET_FILE:fcomb> --scene ${PROJECT_SOURCE_DIR}/assets/teapot.gltf --model blinn_phong --model fast_pow
         --model schlick --model spherical_gaussian --model f_kv --model f_kub --model f_kub2 --model f_comb
         --model f_comb_fit --model f_comb_minimax --against ${PROJECT_SOURCE_DIR}/report/data/lavapipe_jit_fragment.json)
set_tests_properties(lavapipe_jit_fragment PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME lavapipe_jit_fragment_doc COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/lavapipe_jit.py table
         ${PROJECT_SOURCE_DIR}/report/data/lavapipe_jit_fragment.json ${PROJECT_SOURCE_DIR}/docs/lavapipe-costs.md
         --block jit-fragment --check)

# host/'s folders include only the folders below them, as docs/architecture.md's layers table says.
add_test(NAME architecture_layers COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_layers.py
         ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/docs/architecture.md)

# The shared Khronos sample assets render as themselves with the default glTF shading (tools/khronos_gallery.py
# --check: no washout beyond the assets' own colours, TextureCoordinateTest's checkers dark, metals darker than
# dielectrics away from highlights); skipped where ../shared is absent. Fails with --render-args "--shading paper".
add_test(NAME khronos_gallery COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/khronos_gallery.py
         $<TARGET_FILE:fcomb> ${CMAKE_CURRENT_BINARY_DIR}/khronos_gallery --size 256 --check)
set_tests_properties(khronos_gallery PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# The command line: exit codes, one-line errors, well-formed JSON, no half-written files.
add_test(NAME cli_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract_test.sh $<TARGET_FILE:fcomb>
                                   $<TARGET_FILE:fcomb-core>)

add_subdirectory(vk)
add_subdirectory(conform)
add_subdirectory(render)
add_subdirectory(glsl)

# `fcomb conform` end to end on lavapipe with validation: the command users run on their own driver. Its result
# must be the committed report/data/conform.json (the README's conformance table) within the tolerance
# tools/readme_tables.py states: a fresh run that moves a published number fails here.
add_test(NAME conform_cli
         COMMAND bash -c [=["$0" conform --validation --json "$1" && "$2" "$3" compare conform "$1" "$4"]=]
                 $<TARGET_FILE:fcomb> ${CMAKE_CURRENT_BINARY_DIR}/conform.json ${FCOMB_PYTHON}
                 ${PROJECT_SOURCE_DIR}/tools/readme_tables.py ${PROJECT_SOURCE_DIR}/report/data/conform.json)
set_tests_properties(conform_cli PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 600)
# The usual way to force validation on, through the loader: its "forced enabled" notice is reported as a loader
# notice, not counted as a validation message (which would fail every run).
add_test(NAME conform_cli_loader_forced_validation
         COMMAND bash -c [=[out=$("$0" conform --validation --variant f_kv --variant f_comb --cosines 256 --shininess 8 2>&1)
                         rc=$?; echo "$out" | tail -3
                         echo "$out" | grep -q "loader notice.*forced enabled" && [ $rc -eq 0 ]]=] $<TARGET_FILE:fcomb>)
set_tests_properties(conform_cli_loader_forced_validation PROPERTIES
                     ENVIRONMENT "${FCOMB_VK_TEST_ENV};VK_LOADER_LAYERS_ENABLE=*validation" LABELS vulkan TIMEOUT 300)

# The benchmark and the report end to end, tiny: they run, their outputs are well formed. No timing is asserted.
add_test(NAME bench_cli_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_report_smoke.sh $<TARGET_FILE:fcomb>
         ${PROJECT_SOURCE_DIR}/.venv/bin/python)
set_tests_properties(bench_cli_smoke PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 600)

# The README's Fig. 8 and beyond-the-paper render metrics: a fresh render matches report/data/render/ within the
# stated tolerance (tools/readme_tables.py compare render).
add_test(NAME render_metrics COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_metrics_test.sh $<TARGET_FILE:fcomb>
                                     ${FCOMB_PYTHON})
set_tests_properties(render_metrics PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 600)

# `fcomb render --max-error`: the budget decides which pipelines are built.
add_test(NAME render_budget COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_budget_test.sh $<TARGET_FILE:fcomb>
         ${PROJECT_SOURCE_DIR}/assets/sphere.gltf)
set_tests_properties(render_budget PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 300)

# The physically based models of the paper's survey (Cook-Torrance, Löw ABC) and the shininess-roughness mappings.
add_executable(fcomb_pbr_tests pbr_test.cpp)
target_link_libraries(fcomb_pbr_tests PRIVATE fcomb_models GTest::gtest_main)
gtest_discover_tests(fcomb_pbr_tests TEST_PREFIX "pbr." DISCOVERY_TIMEOUT 60)

# Reliability (issue 7): malformed-scene corpus, CLI bad numbers, repeated runs (tests/corpus/).
add_subdirectory(corpus)

# Engine integration (issue 8): the installed package and its consumer, the single-file GLSL, SPIRV-Cross
# translation to HLSL and MSL, and the BRDF Explorer export.
add_subdirectory(package)
add_subdirectory(translate)
add_subdirectory(brdf)

# The live viewer (fcomb view) under Xvfb.
add_subdirectory(view)

# libFuzzer target (tools/fuzz.sh configures build-fuzz/ with clang and -DFCOMB_BUILD_FUZZERS=ON).
# fuzz_bounded runs it for 60 s in build/fuzz/ (its own clang build), seeded with the malformed-scene corpus;
# skipped (exit 77) without clang-14's libFuzzer runtime.
add_test(NAME fuzz_bounded COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_bounded.sh ${PROJECT_SOURCE_DIR}
                                   ${CMAKE_BINARY_DIR}/fuzz 60)
set_tests_properties(fuzz_bounded PROPERTIES LABELS reliability SKIP_RETURN_CODE 77 TIMEOUT 900)
option(FCOMB_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(FCOMB_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
# fcomb render --model cook_torrance / low_abc on lavapipe with validation: highlight position, CPU reference, no NaN.
add_executable(fcomb_pbr_render_tests render/pbr_render_test.cpp)
target_link_libraries(fcomb_pbr_render_tests PRIVATE fcomb_render fcomb_render_test_scenes GTest::gtest_main)
target_include_directories(fcomb_pbr_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # lavapipe_fixture.hpp
fcomb_discover_vulkan_tests(fcomb_pbr_render_tests PREFIX "render." TIMEOUT 300)

# Every model compiled by Mesa's AMD compiler (RADV/ACO) on null hardware, no GPU needed (docs/gpu-isa.md): the
# counts of tools/radv_isa.py are the committed report/data/radv_isa.json's (same Mesa version and family, within
# 10 %; the edited-copy checks show a moved count fails), skipped (77) where no RADV null device can be made.
add_test(NAME radv_isa COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/isa/radv_isa_test.sh ${FCOMB_PYTHON}
                               ${PROJECT_SOURCE_DIR}/tools/radv_isa.py $<TARGET_FILE:fcomb-core>
                               ${PROJECT_SOURCE_DIR}/report/data/radv_isa.json)
set_tests_properties(radv_isa PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# docs/gpu-isa.md's generated table is what the committed report/data/radv_isa.json gives.
add_test(NAME radv_isa_doc COMMAND ${FCOMB_PYTHON} ${PROJECT_SOURCE_DIR}/tools/radv_isa.py table
         ${PROJECT_SOURCE_DIR}/report/data/radv_isa.json ${PROJECT_SOURCE_DIR}/docs/gpu-isa.md --check)
# How the tool reads a dump (a small one written in the test; no driver needed).
add_test(NAME radv_isa_parse COMMAND ${FCOMB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/isa/radv_isa_parse_test.py)
# The error budget per GPU target: the committed RADV counts of navi21 as --costs change what the budget picks.
add_test(NAME radv_isa_costs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/isa/radv_costs_test.sh $<TARGET_FILE:fcomb> ${FCOMB_PYTHON}
                                     ${PROJECT_SOURCE_DIR})
set_tests_properties(radv_isa_costs PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 120)
