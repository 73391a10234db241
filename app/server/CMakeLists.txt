# The render server's library: the protocol's sessions, the accept loop and the render backend
# (linked by vseeds-server and its tests). Frames, image patches and the client are in
# ui/remote (vseeds_remote), which the explorer links too.
add_library(vseeds_server STATIC
  listen_address.cpp client_inbox.cpp session.cpp server.cpp in_process_backend.cpp
  volume_description.cpp open_scene.cpp served_files.cpp render_timing.cpp)
target_link_libraries(vseeds_server PUBLIC vseeds_remote vseeds_app_scene vseeds_core Threads::Threads PRIVATE vseeds_warnings)
# Under mpirun (app/mpi, where MPI is found): rank 0's MpiBackend, the other ranks' loop and the
# questions every rank answers its share of.
if(TARGET vseeds_mpi)
  add_library(vseeds_server_mpi STATIC mpi_backend.cpp mpi_questions.cpp)
  target_link_libraries(vseeds_server_mpi PUBLIC vseeds_server vseeds_mpi PRIVATE vseeds_warnings)
endif()
