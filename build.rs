//! Build script: makes the binary find the libpython pyo3 links against and tells the runtime
//! layer (src/sumo/runtime.rs) which interpreter that is.
//!
//! Emits, for every target (library, binaries, tests, examples):
//! - an rpath (`-Wl,-rpath,<libdir>`, RUNPATH in the ELF) to the interpreter's libpython, so
//!   no LD_LIBRARY_PATH is needed;
//! - `GOALCOM_PYTHON`: that interpreter's executable, used for `python3 -m venv`;
//! - `GOALCOM_PY_VERSION`: its `major.minor`;
//! - `GOALCOM_PY_PLATLIB`: the venv-relative platlib (`lib/python3.11/site-packages`), from the
//!   interpreter's own `sysconfig`, so a venv can be checked for libsumo without starting Python.

use std::process::Command;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=PYO3_PYTHON");
    pyo3_build_config::add_libpython_rpath_link_args();

    let config = pyo3_build_config::get();
    let Some(python) = config.executable() else {
        panic!("pyo3 found no Python executable; set PYO3_PYTHON to a CPython 3 interpreter");
    };
    let version = config.version();
    println!("cargo:rustc-env=GOALCOM_PYTHON={python}");
    println!(
        "cargo:rustc-env=GOALCOM_PY_VERSION={}.{}",
        version.major, version.minor
    );

    let out = Command::new(python)
        .args([
            "-c",
            "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', \
             vars={'base': '', 'platbase': ''}))",
        ])
        .output()
        .unwrap_or_else(|e| panic!("running {python}: {e}"));
    assert!(
        out.status.success(),
        "{python} could not report its platlib: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let platlib = String::from_utf8_lossy(&out.stdout);
    let platlib = platlib.trim().trim_start_matches('/');
    assert!(!platlib.is_empty(), "{python} reported an empty platlib");
    println!("cargo:rustc-env=GOALCOM_PY_PLATLIB={platlib}");
}
