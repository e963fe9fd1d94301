if(HS_BUILD_TESTS)
  include(GoogleTest)

  set(HS_TEST_SOURCES
    test_benchsuite.cpp
    test_cli.cpp
    test_cli_safety.cpp
    test_complex.cpp
    test_curvature.cpp
    test_deal.cpp
    test_delaunay2d.cpp
    test_delaunay3d.cpp
    test_description.cpp
    test_design_doc.cpp
    test_engine.cpp
    test_hostile.cpp
    test_writers.cpp
    test_io.cpp
    test_jobs.cpp
    test_page.cpp
    test_perm.cpp
    test_seams.cpp
    test_sites.cpp
    test_selfcheck.cpp
    test_share.cpp
    test_timeline.cpp
    test_trusted_file.cpp
    test_untrusted_inputs.cpp
    test_validate.cpp
  )
  set(HS_TEST_LIBS hyperslice_jobs hyperslice_cluster hyperslice_io hyperslice_meshing hyperslice_benchsuite hyperslice_topology nlohmann_json::nlohmann_json)
  if(HS_WITH_GRAPHICS)
    list(APPEND HS_TEST_SOURCES test_cli_graphics.cpp test_demo.cpp test_render.cpp)
    list(APPEND HS_TEST_LIBS hyperslice_render hyperslice_demo)
  endif()

  if(HS_WITH_VTK)
    list(APPEND HS_TEST_SOURCES test_import.cpp)
    list(APPEND HS_TEST_LIBS hyperslice_import hyperslice_vtkfile hyperslice_vtkpeer VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::IOXML VTK::IOParallelXML VTK::IOGeometry)
  endif()

  if(HS_WITH_GLTF)
    list(APPEND HS_TEST_SOURCES test_gltf.cpp)
    list(APPEND HS_TEST_LIBS meshoptimizer::meshoptimizer TinyGLTF::TinyGLTF)
  endif()
  if(HS_WITH_CGAL)
    list(APPEND HS_TEST_SOURCES test_seams_cgal.cpp)
    list(APPEND HS_TEST_LIBS hs_cgal)
  endif()

  if(HS_WITH_MPI)
    list(APPEND HS_TEST_SOURCES test_mpi.cpp)
  endif()

  if(HS_WITH_REGINA)
    list(APPEND HS_TEST_SOURCES test_regina.cpp)
    list(APPEND HS_TEST_LIBS hyperslice_regina Regina::engine)
  endif()

  add_executable(hs_tests ${HS_TEST_SOURCES})
  target_include_directories(hs_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hs_tests PRIVATE ${HS_TEST_LIBS} ZLIB::ZLIB GTest::gtest_main hs_warnings)
  target_compile_definitions(hs_tests PRIVATE
    HS_BINARY="$<TARGET_FILE:hyperslice>"
    HS_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    HS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HS_WITH_GRAPHICS=$<BOOL:${HS_WITH_GRAPHICS}>
    HS_WITH_GMSH=$<BOOL:${HS_WITH_GMSH}>
    HS_WITH_VTK=$<BOOL:${HS_WITH_VTK}>
    HS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(hs_tests hyperslice)
  set(HS_TEST_ENVIRONMENT "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-cache;HOME=${CMAKE_BINARY_DIR};XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/xdg-cache")
  # The suite runs a few cases per process: one ctest per GoogleTest suite, the larger suites
  # split into shards of about six cases (GoogleTest's own sharding), so the meshes a suite's
  # cases share are made once per process and the process starts are few (measured in the
  # notebook, docs/PERFORMANCE.md). -DHS_TEST_PER_CASE=ON gives one ctest per case instead.
  option(HS_TEST_PER_CASE "One ctest per test case instead of per suite" OFF)
  if(HS_TEST_PER_CASE)
    gtest_discover_tests(hs_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${HS_TEST_ENVIRONMENT}")
  else()
    set(hs_cases "")
    foreach(src ${HS_TEST_SOURCES})
      file(STRINGS "${src}" heads REGEX "^TEST(_P|_F)?\\(")
      foreach(head ${heads})
        string(REGEX REPLACE "^TEST(_P|_F)?\\(([A-Za-z0-9_]+),.*" "\\2" suite "${head}")
        list(APPEND hs_cases "${suite}")
        # A parameterized case runs once per complex of the zoo (tests/test_support.h).
        if(head MATCHES "^TEST_P")
          foreach(k RANGE 9)
            list(APPEND hs_cases "${suite}")
          endforeach()
        endif()
      endforeach()
    endforeach()
    set(hs_suites ${hs_cases})
    list(REMOVE_DUPLICATES hs_suites)
    foreach(suite ${hs_suites})
      set(of_suite ${hs_cases})
      list(FILTER of_suite INCLUDE REGEX "^${suite}$")
      list(LENGTH of_suite cases)
      math(EXPR shards "(${cases} + 5) / 6")
      math(EXPR last "${shards} - 1")
      foreach(shard RANGE ${last})
        set(name "${suite}")
        if(shards GREATER 1)
          math(EXPR number "${shard} + 1")
          set(name "${suite}/${number}of${shards}")
        endif()
        add_test(NAME "${name}" COMMAND hs_tests "--gtest_filter=${suite}.*:*/${suite}.*")
        set_tests_properties("${name}" PROPERTIES ENVIRONMENT
          "${HS_TEST_ENVIRONMENT};GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${shard}")
      endforeach()
    endforeach()
  endif()

  # The page of `hyperslice share` in headless Chromium over the DevTools protocol
  # (tests/web/test_page.py); skipped (77) without Chromium or where the build has no slicer.
  if(HS_EMXX)
    add_test(NAME Web.ThePageSlicesTheComplexAsTheEngineDoes
      COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/web/test_page.py" "$<TARGET_FILE:hyperslice>"
              "${CMAKE_CURRENT_BINARY_DIR}/tmp/web")
    set_tests_properties(Web.ThePageSlicesTheComplexAsTheEngineDoes PROPERTIES ENVIRONMENT "${HS_TEST_ENVIRONMENT}"
                         SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
  # A sweep as glTF in Khronos' validator and three.js's GLTFLoader (tests/web/test_gltf.py; the
  # npm packages of tests/web/package.json, which scripts/setup.sh installs); skipped (77) without.
  if(HS_WITH_GLTF)
    add_test(NAME Web.SweepsAsGltfPassKhronosValidatorAndThreeJs
      COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/web/test_gltf.py" "$<TARGET_FILE:hyperslice>"
              "${CMAKE_CURRENT_BINARY_DIR}/tmp/web-gltf")
    set_tests_properties(Web.SweepsAsGltfPassKhronosValidatorAndThreeJs PROPERTIES ENVIRONMENT "${HS_TEST_ENVIRONMENT}"
                         SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()

  # Every output read back by VTK, meshio and ParaView's pvpython, and the README's table of
  # what survives made from their answers (tests/interop/test_interop.py).
  if(HS_WITH_VTK AND HS_WITH_GLTF)
    add_test(NAME Interop.EveryOutputReadBackByTheToolsAsTheReadmeSays
      COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/interop/test_interop.py" "$<TARGET_FILE:hyperslice>"
              "${CMAKE_CURRENT_BINARY_DIR}/tmp/interop")
    set_tests_properties(Interop.EveryOutputReadBackByTheToolsAsTheReadmeSays PROPERTIES
                         ENVIRONMENT "${HS_TEST_ENVIRONMENT}" TIMEOUT 600)
  endif()

  # A launch with two arguments out of the kernel's order does not compile; in order, it does
  # (tests/compile_fail/swapped_arguments.cpp). Runs the compiler on the generated signatures.
  add_test(NAME ProgramLaunch.SwappedArgumentsDoNotCompile
    COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}"
            "-DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/swapped_arguments.cpp"
            "-DINCLUDES=${PROJECT_SOURCE_DIR}/host;${PROJECT_SOURCE_DIR}/kernels;${PROJECT_BINARY_DIR}/kernels/include"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/expect_compile_failure.cmake")

endif()

# The fuzz targets (scripts/fuzz.sh): configure with clang, -DHS_FUZZ=ON and
# -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS. complex: the .hsc loader; description: model
# description files; import: .vtu, .vtk and .msh.
if(HS_FUZZ)
  add_executable(hs_fuzz_complex fuzz/fuzz_complex.cpp)
  target_link_libraries(hs_fuzz_complex PRIVATE hyperslice_engine)
  target_link_options(hs_fuzz_complex PRIVATE -fsanitize=fuzzer)
  add_executable(hs_fuzz_description fuzz/fuzz_description.cpp)
  target_include_directories(hs_fuzz_description PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hs_fuzz_description PRIVATE hyperslice_meshing)
  target_link_options(hs_fuzz_description PRIVATE -fsanitize=fuzzer)
  add_executable(hs_fuzz_import fuzz/fuzz_import.cpp)
  target_include_directories(hs_fuzz_import PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hs_fuzz_import PRIVATE hyperslice_import hyperslice_vtkfile)
  target_link_options(hs_fuzz_import PRIVATE -fsanitize=fuzzer)
  add_dependencies(hs_fuzz_import hyperslice-vtk hyperslice-gmsh)
endif()
