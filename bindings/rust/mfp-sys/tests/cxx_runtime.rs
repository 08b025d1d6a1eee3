//! The C++ runtime the build script links, for the targets README.md names.
#[path = "../link/cxx_runtime.rs"]
mod cxx_runtime;

use cxx_runtime::cxx_runtime_for;

#[test]
fn each_target_gets_its_own_cxx_runtime() {
    let table = [
        (("linux", "gnu"), Some("stdc++")),
        (("linux", "musl"), Some("stdc++")),
        (("windows", "gnu"), Some("stdc++")), // MinGW
        (("windows", "msvc"), None),
        (("macos", ""), Some("c++")),
        (("ios", ""), Some("c++")),
        (("freebsd", ""), Some("c++")),
        (("openbsd", ""), Some("c++")),
        (("android", ""), Some("c++_shared")),
    ];
    for ((os, env), want) in table {
        assert_eq!(cxx_runtime_for(os, env), want, "{os}-{env}");
    }
}
