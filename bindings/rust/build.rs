//! Builds libmfp.a with the repository's own Makefile into OUT_DIR and links
//! it statically, with libfixmath (static) and libstdc++.
use std::env;
use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let root = manifest.join("../..");
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("OUT_DIR")).join("mfp");

    for watched in ["core", "capi", "Makefile"] {
        println!("cargo:rerun-if-changed={}", root.join(watched).display());
    }
    for var in ["CC", "CXX", "OPT"] {
        println!("cargo:rerun-if-env-changed={var}");
    }

    build_library(&root, &out);
    println!("cargo:rustc-link-search=native={}", out.display());
    println!("cargo:rustc-link-lib=static=mfp");
    println!("cargo:rustc-link-search=native={}", fixmath_dir().display());
    println!("cargo:rustc-link-lib=static=libfixmath");
    println!("cargo:rustc-link-lib=dylib=stdc++");
}

/// `make -C <root> BUILD_DIR=<out> <out>/libmfp.a`. CC, CXX and OPT reach
/// make through the environment. A parent make's jobserver is not ours to
/// use (its descriptors may be closed); cargo's own is, through
/// CARGO_MAKEFLAGS, so the sub-make shares cargo's job slots.
fn build_library(root: &Path, out: &Path) {
    let make = env::var_os("MAKE").unwrap_or_else(|| "make".into());
    let mut command = Command::new(make);
    command
        .arg("-C")
        .arg(root)
        .arg(format!("BUILD_DIR={}", out.display()))
        .arg(out.join("libmfp.a"))
        .env_remove("MFLAGS")
        .env_remove("MAKELEVEL");
    match env::var_os("CARGO_MAKEFLAGS") {
        Some(flags) => command.env("MAKEFLAGS", flags),
        None => command.env_remove("MAKEFLAGS"),
    };
    // make's own output goes to stderr, which cargo shows only on failure.
    let status = command
        .stdout(std::process::Stdio::from(std::io::stderr()))
        .status()
        .expect("cannot run make");
    assert!(status.success(), "building libmfp.a failed ({status})");
}

/// Where the C compiler finds liblibfixmath.a (`/usr/lib/<multiarch>` on
/// Debian), so that `static=libfixmath` resolves on any architecture.
fn fixmath_dir() -> PathBuf {
    let cc = env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let output = Command::new(cc.split_whitespace().next().unwrap_or("cc"))
        .args(cc.split_whitespace().skip(1))
        .arg("-print-file-name=liblibfixmath.a")
        .output()
        .expect("cannot run the C compiler to find liblibfixmath.a");
    let path = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    // Without the file the compiler echoes the bare name back.
    assert!(path.is_absolute() && path.exists(), "liblibfixmath.a not found (install libfixmath-dev)");
    path.canonicalize().unwrap().parent().unwrap().to_path_buf()
}
