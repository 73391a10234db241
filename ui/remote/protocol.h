// The version of vseeds-server's protocol (app/server/README.md) that both ends speak.
#pragma once

namespace vs::server {

// 2 added the slice, probe, pick and volume_facts messages; a version 1 hello is still welcome
// (it may send only the version 1 messages).
// 2 added the slice, probe, pick and volume_facts questions; a server still welcomes a version 1
// hello, whose client sends only version 1 messages.
inline constexpr int kProtocolVersion = 2;
inline constexpr int kOldestProtocolVersion = 1;

}  // namespace vs::server
