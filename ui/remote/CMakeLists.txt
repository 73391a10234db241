# vseeds_remote: vseeds-server's protocol as both ends speak it (frames, image patches, the
# protocol version), the client library and the explorer's RemoteWorker. No GL and no app/
# code: the explorer links it, and so does vseeds-server (app/ may use ui/, never the reverse).
file(GLOB VSEEDS_REMOTE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vseeds_remote STATIC ${VSEEDS_REMOTE_SOURCES})
target_link_libraries(vseeds_remote PUBLIC vseeds_explorer_core vseeds_core Threads::Threads
                      PRIVATE ZLIB::ZLIB vseeds_warnings)
