//! Which C++ runtime a target links mfp's C++17 core against; shared by the
//! build script and its test (tests/cxx_runtime.rs).

/// The runtime library for a target, by cargo's `target_os` and
/// `target_env`: none for MSVC (its objects name their runtime themselves),
/// libc++ where it is the system's (Apple, the BSDs), libc++_shared on
/// Android, libstdc++ elsewhere (GNU/Linux, MinGW).
pub fn cxx_runtime_for(target_os: &str, target_env: &str) -> Option<&'static str> {
    match (target_os, target_env) {
        (_, "msvc") => None,
        ("macos" | "ios" | "tvos" | "watchos" | "visionos" | "freebsd" | "openbsd" | "netbsd" | "dragonfly", _) => {
            Some("c++")
        }
        ("android", _) => Some("c++_shared"),
        _ => Some("stdc++"),
    }
}
