cmake_minimum_required(VERSION 3.12...3.25)
project(Surface_mesh_spherical_parameterization_Tests)

if(NOT TARGET Surface_mesh_spherical_parameterization)
  message(FATAL_ERROR "Configure the tests from the top-level CMakeLists.txt of the package")
endif()

if(SMSP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SMSP_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  foreach(t fuzz_read fuzz_certify)
    add_executable(${t} fuzz/${t}.cpp)
    target_link_libraries(${t} PRIVATE Surface_mesh_spherical_parameterization)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  add_executable(make_read_seeds fuzz/make_read_seeds.cpp)
  target_link_libraries(make_read_seeds PRIVATE CGAL::CGAL)
endif()
if(NOT BUILD_TESTING)
  return()
endif()

foreach(t test_validation test_solver test_hard_inputs test_baselines test_optimizer test_file_limits
        test_applications)
  create_single_source_cgal_program("${t}.cpp")
  target_link_libraries(${t} PRIVATE Surface_mesh_spherical_parameterization)
  target_compile_definitions(${t} PRIVATE SMSP_SHARED_MESHES_DEFAULT="${SMSP_SHARED_MESHES}")
  # Checks stay on in Release; the package's own code keeps its release settings.
endforeach()
if(SMSP_SANITIZE)
  target_compile_definitions(test_hard_inputs PRIVATE SMSP_SANITIZED_BUILD)
endif()
# OpenMesh (Debian's libopenmesh-dev) through CGAL's BGL adapter.
find_package(OpenMesh CONFIG QUIET)
if(TARGET OpenMeshCore)
  create_single_source_cgal_program("test_openmesh.cpp")
  target_link_libraries(test_openmesh PRIVATE Surface_mesh_spherical_parameterization OpenMeshCore)
  target_compile_definitions(test_openmesh PRIVATE SMSP_SHARED_MESHES_DEFAULT="${SMSP_SHARED_MESHES}")
else()
  message("NOTICE: OpenMesh not found (Debian: libopenmesh-dev); test_openmesh is not built.")
endif()

# The command-line tool: exit code and one-line reason, on bundled inputs.
set(tool $<TARGET_FILE:spherical_parameterize>)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Test `name`: `program` with `args` exits with `expect_exit` and prints a match of `regex`.
function(program_test name program expect_exit regex args)
  string(REPLACE ";" "|" args "${args}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DTOOL=${program} -DEXPECT_EXIT=${expect_exit} "-DREGEX=${regex}"
                   "-DARGS=${args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  set_tests_properties(${name} PROPERTIES LABELS Surface_mesh_spherical_parameterization_Tests)
endfunction()
function(tool_test name expect_exit regex args)
  program_test(tool_${name} ${tool} ${expect_exit} "${regex}" "-q;${args}")
endfunction()
set(out ${CMAKE_CURRENT_BINARY_DIR})
tool_test(help 0 "--weights" "--help")
tool_test(dragknob_tutte 0 "certificate: bijective" "${data}/dragknob.off;${out}/dragknob_sphere.off;--report;${out}/dragknob.json")
tool_test(verify_own_output 0 "certificate: bijective" "--verify;${data}/dragknob.off;${out}/dragknob_sphere.off")
set_tests_properties(tool_verify_own_output PROPERTIES DEPENDS tool_dragknob_tutte)
tool_test(verify_wrong_connectivity 1 "not the connectivity" "--verify;${data}/dragknob.off;${data}/spot.off")
tool_test(verify_not_bijective 1 "not bijective: 582 negative faces" "--verify;${data}/spot.off;${data}/spot.off")
tool_test(dragknob_stereographic 0 "method stereographic.*certificate: bijective" "--method;stereographic;${data}/dragknob.off;${out}/dragknob_stereo.off;--report;${out}/dragknob_stereo.json")
tool_test(spot_two_hemispheres 0 "method two-hemispheres.*solver: 0 relaxation sweeps, 0 inverse iterations, 0 Newton.*certificate: bijective" "--method;two-hemispheres;${data}/spot.off;${out}/spot_hemispheres.off")
add_test(NAME tool_report_names_method COMMAND ${CMAKE_COMMAND} -E cat ${out}/dragknob_stereo.json)
set_tests_properties(tool_report_names_method PROPERTIES DEPENDS tool_dragknob_stereographic
                     PASS_REGULAR_EXPRESSION "\"method\": \"stereographic\"")
tool_test(not_converged_diagnosis 1 "diagnosis: largest residual [0-9.e+-]+ at vertex [0-9]+; [0-9]+ vertices within a tenth.*NOT CERTIFIED" "--solver;multilevel;--optimize;none;--max-seconds;0;${data}/spot.off;${out}/spot_unsolved.off")
# A run that is not certified leaves an existing OUTPUT as it was; its last iterate is written
# only where asked. An OUTPUT that cannot be written is refused before the work.
file(WRITE ${out}/kept.off "kept\n")
tool_test(failed_run_keeps_output 1 "NOT CERTIFIED: .*kept.off not written" "--optimize;none;--max-seconds;0;${data}/spot.off;${out}/kept.off")
add_test(NAME tool_output_kept COMMAND ${CMAKE_COMMAND} -E cat ${out}/kept.off)
set_tests_properties(tool_output_kept PROPERTIES DEPENDS tool_failed_run_keeps_output PASS_REGULAR_EXPRESSION "^kept\n$")
tool_test(write_uncertified 1 "NOT CERTIFIED: .*last iterate written to [^\n]*spot_last_iterate.off"
          "--optimize;none;--max-seconds;0;--write-uncertified;${out}/spot_last_iterate.off;${data}/spot.off;${out}/x.off")
tool_test(output_not_writable 1 "cannot write [^\n]*no_such_directory/x.off \\(does its directory exist" "${data}/spot.off;${out}/no_such_directory/x.off")
tool_test(batch_makes_directory 0 "summary: 1 of 1 meshes certified" "--output-dir;${out}/new/batch;${data}/dragknob.off")
tool_test(dragknob_conformal_weight 0 "optimizer \\(area, conformal weight 1\\).*certificate: bijective" "--conformal-weight;1;${data}/dragknob.off;${out}/dragknob_conformal.off")
tool_test(bad_conformal_weight 1 "the conformal weight must be finite and at least 0" "--conformal-weight=-1;${data}/dragknob.off;${out}/x.off")
tool_test(conformal_weight_without_area 1 "--conformal-weight applies to --optimize area only" "--optimize;isometric;--conformal-weight;1;${data}/dragknob.off;${out}/x.off")
tool_test(bad_method 1 "unknown method 'foo'" "--method;foo;${data}/dragknob.off;${out}/x.off")
tool_test(bad_weights 1 "unknown weights" "--weights;foo;${data}/dragknob.off;${out}/x.off")
tool_test(missing_file 1 "cannot open the file" "${data}/does_not_exist.off;${out}/x.off")
tool_test(empty_file 1 "the file is empty" "${data}/bad_empty.off;${out}/x.off")
tool_test(header_only 1 "no vertices or no faces" "${data}/bad_header_only.off;${out}/x.off")
tool_test(index_out_of_range 1 "vertex index that does not exist" "${data}/bad_index_out_of_range_tet.off;${out}/x.off")
tool_test(boundary 1 "has a boundary" "${data}/bad_boundary_mushroom.off;${out}/x.off")
tool_test(genus3 1 "genus 3" "${data}/bad_genus3_elephant.off;${out}/x.off")
tool_test(nonmanifold_edge 1 "non-manifold edge" "${data}/bad_nonmanifold_edge_cubes.off;${out}/x.off")
tool_test(nonmanifold_vertex 1 "non-manifold vertex" "${data}/bad_nonmanifold_vertex_two_tets.off;${out}/x.off")
tool_test(inconsistent_orientation 1 "not consistently oriented" "${data}/bad_inconsistent_orientation_tet.off;${out}/x.off")
tool_test(quads 1 "faces that are not triangles" "${data}/bad_quads_only_cube.off;${out}/x.off")
tool_test(off_binary_over_ascii 1 "shorter than its header promises: the OFF BINARY header promises 825635104 vertices and 858863648 faces, which take at least 23649439639 bytes; the file has 8404 bytes" "${data}/bad_off_binary_ascii_body.off;${out}/x.off")
tool_test(memory_limit 1 "too large for the memory limit: 2930 vertices and 5856 faces need about 93 MB, the limit is 50 MB" "--max-memory;50;${data}/spot.off;${out}/x.off")

# Many meshes in one call: the failed one is reported and the others are certified; the JSON
# lines end with the summary. The manual's GNU parallel recipe, on two jobs.
tool_test(batch 1 "summary: 2 of 3 meshes certified" "--output-dir;${out};${data}/dragknob.off;${data}/bad_genus3_elephant.off;${data}/spot.off")
add_test(NAME tool_batch_report COMMAND ${CMAKE_COMMAND} -E cat ${out}/report.jsonl)
set_tests_properties(tool_batch_report PROPERTIES DEPENDS tool_batch
                     PASS_REGULAR_EXPRESSION "\"input\":\"[^\"]*bad_genus3_elephant.off\".*\"summary\":{\"certified\":2,")
find_program(GNU_PARALLEL parallel)
if(GNU_PARALLEL)
  add_test(NAME tool_gnu_parallel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_gnu_parallel.sh ${tool} ${out}/parallel
                                          ${data}/dragknob.off ${data}/fandisk.off)
  set_tests_properties(tool_gnu_parallel PROPERTIES PASS_REGULAR_EXPRESSION "certified 2 of 2")
else()
  message("NOTICE: GNU parallel not found (Debian: parallel); its recipe is not tested.")
endif()

# Too little memory: a clear message and exit code 1, not a crash (ASan reserves too much
# address space for an address-space limit).
if(NOT SMSP_SANITIZE)
  add_test(NAME tool_out_of_memory
           COMMAND sh -c "ulimit -v 25000; exec \"$0\" -q \"$1\" \"$2\"; " ${tool} ${data}/fandisk.off ${out}/x.off)
  set_tests_properties(tool_out_of_memory PROPERTIES PASS_REGULAR_EXPRESSION "out of memory: the mesh is too large")
  # Limits from 30 to 140 MB in steps of 10 (fandisk needs about 35; 52 before the supernodal
  # factorization, when 40 MB was too little): success or that message, exit code 0 or 1,
  # never a crash (Eigen's SparseLU, the former default, crashed at 70 to 120 MB).
  add_test(NAME tool_memory_limits
           COMMAND sh -c "for mb in $(seq 30 10 140); do (ulimit -v $((mb * 1000)); exec \"$0\" -q \"$1\" \"$2\") > /dev/null 2>&1; rc=$?; if [ $rc -gt 1 ]; then echo \"exit code $rc under $mb MB\"; exit 1; fi; done; echo no crash"
                   ${tool} ${data}/fandisk.off ${out}/x.off)
  set_tests_properties(tool_memory_limits PROPERTIES PASS_REGULAR_EXPRESSION "no crash")
endif()

# Remeshing: spot on the icosphere of level 3 with the area-preserving map; levels past what
# can be indexed or what the memory limit allows refused before anything is computed or written.
set(remesh $<TARGET_FILE:remesh_on_sphere>)
program_test(remesh_spot ${remesh} 0 "remeshed: 642 vertices, 1280 faces\nhausdorff: [0-9.e-]+ \\(([0-9]|1[0-9])\\.[0-9]+% of the bounding box diagonal\\)"
             "--level;3;${data}/spot.off;${out}/spot_remeshed.off")
program_test(remesh_level_past_indices ${remesh} 1 "level 14: more vertices than a mesh can index" "--level;14;${data}/spot.off;${out}/x.off")
program_test(remesh_memory_limit ${remesh} 1 "level 9: 2621442 vertices need about [0-9]+ MB, the limit is 100 MB"
             "--level;9;--max-memory;100;${data}/spot.off;${out}/not_written.off")
add_test(NAME remesh_nothing_written COMMAND ${CMAKE_COMMAND} -E cat ${out}/not_written.off)
set_tests_properties(remesh_nothing_written PROPERTIES DEPENDS remesh_memory_limit WILL_FAIL TRUE)

# Spherical harmonics: the table of errors down to degree 8; a degree too large refused.
set(harmonics $<TARGET_FILE:spherical_harmonics>)
program_test(harmonics_spot ${harmonics} 0 "81 harmonics in [0-9.]+ s.*\n\\| 8 \\| [0-9.]+ \\| [0-9.]+ \\|"
             "--degree;8;--output;${out}/spot_harmonics.off;${data}/spot.off")
program_test(harmonics_degree_too_large ${harmonics} 1 "the degree is at most 1000" "--degree;5000;${data}/spot.off")

# Texture coordinates: both layouts on spot, written as OBJ and read back.
if(TARGET sphere_uv)
  set(uv $<TARGET_FILE:sphere_uv>)
  program_test(uv_cube ${uv} 0 "cube layout: [0-9]+ texture vertices for 2930 vertices, [0-9]+ faces across a seam, 0 inverted\nwrote [^\n]*: read back 5856 faces"
               "${data}/spot.off;${out}/spot_cube.obj")
  program_test(uv_equirectangular ${uv} 0 "equirectangular layout: .*, 0 inverted\nwrote [^\n]*: read back 5856 faces"
               "--layout;equirectangular;${data}/spot.off;${out}/spot_equirectangular.obj")
endif()

# Correspondence: colors of spot on dragknob, a morph between them; landmarks out of range and a
# table of the wrong size refused, nothing written.
set(transfer $<TARGET_FILE:transfer_attributes>)
program_test(transfer_spot_dragknob ${transfer} 0 "rotation: best rotation on the sphere.*wrote [^\n]*: 161 vertices of B with A's positions as colors"
             "${data}/spot.off;${data}/dragknob.off;${out}/dragknob_colors.ply")
program_test(transfer_landmarks_out_of_range ${transfer} 1 "landmark pair \\(3, 999999\\): a vertex index is out of range"
             "--landmarks;${data}/landmarks_out_of_range.txt;${data}/spot.off;${data}/dragknob.off;${out}/not_written.ply")
program_test(transfer_attribute_wrong_size ${transfer} 1 "3 rows, but mesh A has 2930 vertices"
             "--attribute;${data}/attribute_three_rows.txt;${data}/spot.off;${data}/dragknob.off;${out}/not_written.ply")
add_test(NAME transfer_nothing_written COMMAND ${CMAKE_COMMAND} -E cat ${out}/not_written.ply)
set_tests_properties(transfer_nothing_written PROPERTIES WILL_FAIL TRUE
                     DEPENDS "transfer_landmarks_out_of_range;transfer_attribute_wrong_size")
if(TARGET morph_meshes)
  file(MAKE_DIRECTORY ${out}/morph)
  program_test(morph_spot_dragknob $<TARGET_FILE:morph_meshes> 0 "wrote 3 frames of 642 vertices"
               "--frames;3;--level;3;--panel-size;32;${data}/spot.off;${data}/dragknob.off;${out}/morph")
endif()

# The renderer writes a PNG of the expected size (3 panels of 64 pixels; then 2 of 50).
if(TARGET render_spheres)
  add_test(NAME render_spheres_png
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:render_spheres> -DPNG=${out}/render_test.png
                   -DWIDTH=192 -DHEIGHT=64
                   "-DARGS=--methods|tutte,two-hemispheres|--panel-size|64|-o|${out}/render_test.png|${data}/dragknob.off"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake)
  add_test(NAME render_spheres_area_png
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:render_spheres> -DPNG=${out}/render_area_test.png
                   -DWIDTH=100 -DHEIGHT=50
                   "-DARGS=--methods|stereographic|--color|area|--panel-size|50|-o|${out}/render_area_test.png|${data}/dragknob.off"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake)
  add_test(NAME render_spheres_checker_png
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:render_spheres> -DPNG=${out}/render_checker_test.png
                   -DWIDTH=100 -DHEIGHT=50
                   "-DARGS=--methods|area|--color|cube|--panel-size|50|-o|${out}/render_checker_test.png|${data}/dragknob.off"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake)
  set_tests_properties(render_spheres_png render_spheres_area_png render_spheres_checker_png PROPERTIES
                       LABELS Surface_mesh_spherical_parameterization_Tests)
endif()

# The benchmark runs (its tables are produced by hand, in Release, outside ctest).
if(TARGET benchmark_sphere)
  add_test(NAME benchmark_smoke COMMAND benchmark_sphere --weights tutte,authalic ${data}/dragknob.off)
  # After the seven columns from the solver to the certificate (CMake's regular expressions have no {n}):
  # the total, one Laplacian solve, their ratio.
  set_tests_properties(benchmark_smoke PROPERTIES PASS_REGULAR_EXPRESSION
                       "dragknob.off \\| 161 \\| authalic \\| [^|]*\\| [^|]*\\| [^|]*\\| [^|]*\\| [^|]*\\| [^|]*\\| [^|]*\\| [0-9.]+ \\| 0\\.[0-9][0-9][0-9][0-9] \\| [0-9]+\\.[0-9] \\|.*certified")
  add_test(NAME benchmark_diagnosis COMMAND benchmark_sphere --weights tutte --max-seconds 0 ${data}/spot.off)
  set_tests_properties(benchmark_diagnosis PROPERTIES PASS_REGULAR_EXPRESSION
                       "spot.off \\| 2930 \\| tutte .*bijective, not converged.*did not converge stopped.*\n- [^\n]*spot.off, tutte, block-ldlt: largest residual [0-9.e+-]+ at vertex")
  add_test(NAME benchmark_profile COMMAND benchmark_sphere --weights tutte --profile ${data}/spot.off)
  set_tests_properties(benchmark_profile PROPERTIES PASS_REGULAR_EXPRESSION
                       "Profile of spot.off, tutte, block-ldlt.*\n\\| 2930 \\| [1-9][0-9]* \\| [1-9][0-9]* \\|.*Total: [1-9][0-9]* factorizations")
  add_test(NAME benchmark_distortion_smoke COMMAND benchmark_distortion --max-seconds 30 ${data}/dragknob.off)
  set_tests_properties(benchmark_distortion_smoke PROPERTIES
                       PASS_REGULAR_EXPRESSION "dragknob.off \\| 161 \\| two-hemispheres \\| [0-9.]+ / [0-9.]+ \\|.* \\| 0 \\| bijective")

  add_test(NAME benchmark_applications_smoke COMMAND benchmark_applications --queries 2000 --level 3 --degree 8 ${data}/dragknob.off)
  set_tests_properties(benchmark_applications_smoke PROPERTIES
                       PASS_REGULAR_EXPRESSION "dragknob.off \\| 318 \\| certified, area optimizer \\|.*\\| 6000 of 6000 \\|.*\n\\| dragknob.off \\| area optimizer \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| 0 \\|")
  add_test(NAME benchmark_optimize_smoke COMMAND benchmark_optimize --modes area,conformal,isometric ${data}/dragknob.off)
  set_tests_properties(benchmark_optimize_smoke PROPERTIES
                       PASS_REGULAR_EXPRESSION "dragknob.off \\| 161 \\|.*\\| isometric \\|.*\\| build \\|.*\\| certified \\|")
endif()

# The manual builds with zero doxygen warnings.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_test(NAME doc_zero_warnings
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
                   -DDOC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../doc/Surface_mesh_spherical_parameterization
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/doc -DMATHJAX=${SMSP_MATHJAX_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc.cmake)
else()
  message("NOTICE: doxygen not found; the documentation test is not registered.")
endif()
