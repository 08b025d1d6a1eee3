//! Links libmfp.a: a prebuilt one from `MFP_LIB_DIR`, or one built with the
//! repository's own Makefile into OUT_DIR. Then libfixmath (static), unless
//! libmfp.a holds it (FIXMATH_SRC), and the C++ runtime the target needs.
//! It installs nothing: a missing tool or library stops the build with a
//! message that says what to do.
use std::env;
use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

#[path = "link/cxx_runtime.rs"]
mod cxx_runtime;

fn main() {
    println!("cargo:rerun-if-changed=link/cxx_runtime.rs");
    for var in ["MFP_LIB_DIR", "CXXSTDLIB", "FIXMATH_SRC", "CC", "CXX", "OPT"] {
        println!("cargo:rerun-if-env-changed={var}");
    }
    let lib_dir = match env::var_os("MFP_LIB_DIR") {
        Some(dir) => prebuilt(PathBuf::from(dir)),
        None => build_from_source(),
    };
    println!("cargo:rustc-link-search=native={}", lib_dir.display());
    println!("cargo:rustc-link-lib=static=mfp");
    // Built with FIXMATH_SRC (as on Windows), libmfp.a holds fix16.o itself.
    if !has_member(&lib_dir.join("libmfp.a"), b"fix16.o/") {
        let fixmath = find_fixmath(&lib_dir);
        println!("cargo:rustc-link-search=native={}", fixmath.display());
        println!("cargo:rustc-link-lib=static=libfixmath");
    }
    if let Some(runtime) = cxx_runtime() {
        println!("cargo:rustc-link-lib=dylib={runtime}");
    }
}

/// Stops the build with `message` (cargo shows a build script's stderr).
fn fail(message: impl Display) -> ! {
    eprintln!("error: mfp-sys: {message}");
    std::process::exit(1)
}

/// `MFP_LIB_DIR`, which must hold libmfp.a (e.g. `make` in the repository
/// puts it in build/).
fn prebuilt(dir: PathBuf) -> PathBuf {
    if !dir.join("libmfp.a").is_file() {
        let dir = dir.display();
        fail(format_args!("MFP_LIB_DIR={dir} holds no libmfp.a (build it with `make` at the repository root)"));
    }
    dir
}

/// `make -C <root> BUILD_DIR=<out> <out>/libmfp.a`, the repository being
/// three folders up (bindings/rust/mfp-sys). CC, CXX, OPT and FIXMATH_SRC reach make
/// through the environment. A parent make's jobserver is not ours to use
/// (its descriptors may be closed); cargo's own is, through
/// CARGO_MAKEFLAGS, so the sub-make shares cargo's job slots.
fn build_from_source() -> PathBuf {
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let root = manifest.join("../../..");
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("mfp");
    if !root.join("Makefile").is_file() || !root.join("capi/include/mfp.h").is_file() {
        fail(format_args!(
            "the mfp sources are not at {} (this crate builds them from its repository); \
             set MFP_LIB_DIR to a folder with a prebuilt libmfp.a instead",
            root.display()
        ));
    }
    for watched in ["core", "capi", "Makefile"] {
        println!("cargo:rerun-if-changed={}", root.join(watched).display());
    }
    let make = env::var_os("MAKE").unwrap_or_else(|| "make".into());
    let mut command = Command::new(&make);
    command
        .arg("-C")
        .arg(&root)
        .arg(format!("BUILD_DIR={}", out.display()))
        .arg(out.join("libmfp.a"))
        .env_remove("MFLAGS")
        .env_remove("MAKELEVEL");
    match env::var_os("CARGO_MAKEFLAGS") {
        Some(flags) => command.env("MAKEFLAGS", flags),
        None => command.env_remove("MAKEFLAGS"),
    };
    // make's own output goes to stderr, which cargo shows only on failure.
    let status = command.stdout(Stdio::from(std::io::stderr())).status().unwrap_or_else(|e| {
        fail(format_args!(
            "cannot run {} ({e}): install GNU make and a C++17 compiler, or set MFP_LIB_DIR to a prebuilt libmfp.a",
            make.to_string_lossy()
        ))
    });
    if !status.success() {
        fail(format_args!("building libmfp.a with make failed ({status}); make's output is above"));
    }
    out
}

/// Whether the `ar` archive `lib` has a member of this name (a short name is
/// stored, '/'-terminated, in its member header).
fn has_member(lib: &Path, name: &[u8]) -> bool {
    let bytes = std::fs::read(lib).unwrap_or_else(|e| fail(format_args!("cannot read {} ({e})", lib.display())));
    bytes.windows(name.len()).any(|window| window == name)
}

/// The folder of liblibfixmath.a (Debian's libfixmath-dev names it so):
/// `lib_dir` if it holds one, else wherever the C compiler finds it
/// (`/usr/lib/<multiarch>` on Debian), so that it resolves on any
/// architecture.
fn find_fixmath(lib_dir: &Path) -> PathBuf {
    const FILE: &str = "liblibfixmath.a";
    if lib_dir.join(FILE).is_file() {
        return lib_dir.to_path_buf();
    }
    let cc = env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let mut words = cc.split_whitespace();
    let compiler = words.next().unwrap_or("cc");
    let output = Command::new(compiler)
        .args(words)
        .arg(format!("-print-file-name={FILE}"))
        .output()
        .unwrap_or_else(|e| fail(format_args!("cannot run the C compiler `{compiler}` to find {FILE} ({e})")));
    let path = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    // Without the file the compiler echoes the bare name back.
    match path.is_absolute().then(|| path.canonicalize()) {
        Some(Ok(file)) => file.parent().expect("a file has a folder").to_path_buf(),
        _ => fail(format_args!(
            "{FILE} not found by `{compiler} -print-file-name`: install libfixmath (Debian: libfixmath-dev), \
             or put {FILE} beside libmfp.a in MFP_LIB_DIR"
        )),
    }
}

/// The C++ runtime to link: the target's ([`cxx_runtime::cxx_runtime_for`]),
/// unless `CXXSTDLIB` names one, as for the cc crate (`CXXSTDLIB=c++` for a
/// libc++ build on Linux; empty for none).
fn cxx_runtime() -> Option<String> {
    if let Ok(runtime) = env::var("CXXSTDLIB") {
        return (!runtime.is_empty()).then_some(runtime);
    }
    let os = env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let target_env = env::var("CARGO_CFG_TARGET_ENV").unwrap_or_default();
    cxx_runtime::cxx_runtime_for(&os, &target_env).map(str::to_string)
}
