# The render server's library: frames, the protocol's sessions, the accept loop, the render
# backend and the client side (linked by vseeds-server, its tests and, next, the explorer).
add_library(vseeds_server STATIC
  frame_io.cpp image_patch.cpp listen_address.cpp client_inbox.cpp session.cpp server.cpp
  in_process_backend.cpp open_scene.cpp client.cpp)
target_link_libraries(vseeds_server PUBLIC vseeds_app_scene vseeds_core Threads::Threads PRIVATE ZLIB::ZLIB vseeds_warnings)
# Under mpirun (app/mpi, where MPI is found): rank 0's MpiBackend and the other ranks' loop.
if(TARGET vseeds_mpi)
  add_library(vseeds_server_mpi STATIC mpi_backend.cpp)
  target_link_libraries(vseeds_server_mpi PUBLIC vseeds_server vseeds_mpi PRIVATE vseeds_warnings)
endif()
