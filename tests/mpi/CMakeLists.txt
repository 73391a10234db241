# Data-parallel vseeds-render and vseeds-server (label mpi), registered only where MPI and mpirun are found: the MPI
# pieces under mpirun at 1 to 4 ranks, the golden scenes rendered under mpirun against the
# one-process goldens, the CLI (a sequence of edits, per-rank stats, faults) and vseeds-server
# under mpirun (sessions, random sequences, faults). Not in
# sanitizer builds: Open MPI's own allocations and threads are not built for ASan or TSan.
if(NOT TARGET vseeds_mpi OR NOT MPIEXEC_EXECUTABLE OR VSEEDS_SANITIZE)
  return()
endif()
set(_mpirun ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG})

# The MPI pieces (direct send, failure agreement, a rank's part and reductions), run by every rank.
# And the server's questions answered by every rank's share.
add_executable(vseeds_mpi_tests mpi_test_main.cpp direct_send_test.cpp rank_agreement_test.cpp mpi_ranks_test.cpp
  mpi_questions_test.cpp)
target_link_libraries(vseeds_mpi_tests PRIVATE vseeds_mpi vseeds_server_mpi vseeds_warnings GTest::gtest)
target_include_directories(vseeds_mpi_tests PRIVATE ${PROJECT_SOURCE_DIR})
foreach(_np 1 2 3 4)
  add_test(NAME mpi_units_np${_np} COMMAND ${_mpirun} ${_np} $<TARGET_FILE:vseeds_mpi_tests>)
  set_tests_properties(mpi_units_np${_np} PROPERTIES LABELS mpi TIMEOUT 120 PROCESSORS 2)
endforeach()

# Every golden case (tests/golden) through mpirun -np N vseeds-render, compared by the golden
# test itself with the one-process expected images (max abs 1/255, RMSE 1e-4), paths and levels
# included. The wrapper is what the golden test runs in place of vseeds-render.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_render.sh
     CONTENT "#!/bin/sh\n# vseeds-render under mpirun at VSEEDS_MPI_NP ranks (the golden test runs this).\nexec ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} \"\${VSEEDS_MPI_NP:-2}\" $<TARGET_FILE:vseeds-render> \"$@\"\n"
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
foreach(_np 1 2 3 4)
  add_test(NAME mpi_golden_np${_np} COMMAND $<TARGET_FILE:vseeds_golden_tests>)
  set_tests_properties(mpi_golden_np${_np} PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "VSEEDS_GOLDEN_RENDER=${CMAKE_CURRENT_BINARY_DIR}/mpi_render.sh;VSEEDS_MPI_NP=${_np}")
endforeach()

# Every golden case through vseeds-server under mpirun at N ranks: vseeds_server_render
# (tests/server) takes vseeds-render's command line, starts `mpirun -np VSEEDS_MPI_NP
# vseeds-server`, sends the scene and each step as a scene frame and writes what the server
# painted. VSEEDS_GOLDEN_SERVER=1 makes the golden test skip, with the reason, the cases the
# server cannot serve by design (tests/golden/README.md lists them).
foreach(_np 1 2 3 4)
  add_test(NAME mpi_server_golden_np${_np} COMMAND $<TARGET_FILE:vseeds_golden_tests>)
  set_tests_properties(mpi_server_golden_np${_np} PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "VSEEDS_GOLDEN_RENDER=$<TARGET_FILE:vseeds_server_render>;VSEEDS_MPI_NP=${_np};VSEEDS_GOLDEN_SERVER=1")
endforeach()

# vseeds-render under mpirun as users run it (this binary is one process; it starts mpirun).
add_executable(vseeds_mpi_cli_tests mpi_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/cli/cli_test_helpers.cpp)
target_link_libraries(vseeds_mpi_cli_tests PRIVATE vseeds_core vseeds_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(vseeds_mpi_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(vseeds_mpi_cli_tests PRIVATE VSEEDS_BINARY_DIR="${PROJECT_BINARY_DIR}"
                           VSEEDS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(vseeds_mpi_cli_tests vseeds-render)
gtest_discover_tests(vseeds_mpi_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2)

# vseeds-server under mpirun at 1 to 4 ranks (this binary is one process; it starts mpirun):
# each edit of a session against one-process renders, faults, and a long random sequence of
# edits through both vseeds-render --sequence and the server.
add_executable(vseeds_mpi_server_tests mpi_server_test.cpp mpi_server_helpers.cpp mpi_random_sequence_test.cpp
  mpi_server_idle_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/server/server_test_helpers.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_test_helpers.cpp)
target_link_libraries(vseeds_mpi_server_tests PRIVATE vseeds_server vseeds_server_process vseeds_warnings GTest::gtest_main)
target_include_directories(vseeds_mpi_server_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(vseeds_mpi_server_tests PRIVATE VSEEDS_BINARY_DIR="${PROJECT_BINARY_DIR}"
  VSEEDS_MPIEXEC="${MPIEXEC_EXECUTABLE}" VSEEDS_SERVER_BINARY="$<TARGET_FILE:vseeds-server>")
add_dependencies(vseeds_mpi_server_tests vseeds-server vseeds-render)
gtest_discover_tests(vseeds_mpi_server_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2)

# The questions (slice, probe, pick, focus maps, facts) and the explorer's remote worker against
# a two-rank server: the server's and the remote worker's own tests (tests/server,
# tests/remote), their server started under `mpirun -np VSEEDS_MPI_NP` (server_process.h), each
# answer compared with the local volume's (app/server/README.md, Tests). At 3 ranks the
# questions' tests too, whose volume then splits twice.
foreach(_np 2 3)
  add_test(NAME mpi_server_queries_np${_np} COMMAND $<TARGET_FILE:vseeds_server_tests> --gtest_filter=ServerQuery*)
  set_tests_properties(mpi_server_queries_np${_np} PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "VSEEDS_MPI_NP=${_np}")
endforeach()
add_test(NAME mpi_remote_np2 COMMAND $<TARGET_FILE:vseeds_remote_tests>)
set_tests_properties(mpi_remote_np2 PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2 ENVIRONMENT "VSEEDS_MPI_NP=2")
