//! Packager: builds the release library and writes `dist/TrackedStation.fmu`.
//!
//! ```text
//! cargo run --release -p build_fmu                              # build and package linux64
//! cargo run --release -p build_fmu -- --update-model-description  # also rewrite modelDescription/ and docs/variables.md
//! cargo run --release -p build_fmu -- --portable   # link against glibc 2.17 with cargo-zigbuild
//! cargo run --release -p build_fmu -- --binary linux64=a.so --binary win64=b.dll   # package these
//! ```
//!
//! `--portable` needs `cargo-zigbuild` (crates.io) and `ziglang` (PyPI) on the PATH; the
//! binary then requires at most GLIBC_2.17 instead of GLIBC_2.34 (docs/platforms.md).
//! `--binary` packages binaries built elsewhere (`scripts/release.sh` builds them all).
//!
//! Every binary is stripped on the way in (`objcopy`, or `x86_64-w64-mingw32-objcopy` for
//! the DLL); its debug information goes to `dist/debug/` with a debug link to it.
//!
//! The committed `modelDescription/modelDescription.xml` must equal what the variable table
//! generates; the packager refuses to package a drifted copy unless asked to update it.

mod docs;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use tracked_station::fmi::model_description::{model_description, variables_markdown, MODEL_NAME};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

fn fail(msg: impl std::fmt::Display) -> ! {
    eprintln!("build_fmu: {msg}");
    std::process::exit(1);
}

fn main() {
    let update = std::env::args().any(|a| a == "--update-model-description");
    let portable = std::env::args().any(|a| a == "--portable");
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = std::env::var("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|_| root.join("target"));
    let given: Vec<(String, PathBuf)> = std::env::args()
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0] == "--binary")
        .map(|w| match w[1].split_once('=') {
            Some((platform, path)) if PLATFORMS.iter().any(|(p, _, _)| *p == platform) => (platform.to_string(), PathBuf::from(path)),
            _ => fail(format!("--binary {}: expected <platform>=<path>, platform one of linux64, win64", w[1])),
        })
        .collect();
    let binaries = if given.is_empty() { vec![("linux64".to_string(), build_native(&root, &cargo, &target, portable))] } else { given };
    let dist = root.join("dist");
    let debug_dir = dist.join("debug");
    fs::create_dir_all(&debug_dir).unwrap_or_else(|e| fail(e));
    let stripped: Vec<(String, String, Vec<u8>)> = binaries
        .iter()
        .map(|(platform, path)| {
            let (_, file, objcopy) = PLATFORMS.iter().find(|(p, _, _)| p == platform).expect("known platform");
            (platform.clone(), file.to_string(), strip(objcopy, path, &debug_dir.join(format!("{file}.debug")), &dist))
        })
        .collect();

    let xml = model_description();
    let committed_path = root.join("modelDescription").join("modelDescription.xml");
    let committed = fs::read_to_string(&committed_path).unwrap_or_default();
    if committed != xml {
        if update {
            fs::create_dir_all(committed_path.parent().unwrap()).unwrap_or_else(|e| fail(e));
            fs::write(&committed_path, &xml).unwrap_or_else(|e| fail(e));
            eprintln!("build_fmu: updated {}", committed_path.display());
        } else {
            fail(format!("{} differs from what the variable table generates; rerun with --update-model-description and commit it", committed_path.display()));
        }
    }
    // docs/variables.md, the same table for readers
    let page = variables_markdown();
    let page_path = root.join("docs").join("variables.md");
    if fs::read_to_string(&page_path).unwrap_or_default() != page {
        if update {
            fs::write(&page_path, &page).unwrap_or_else(|e| fail(e));
            eprintln!("build_fmu: updated {}", page_path.display());
        } else {
            fail(format!("{} differs from what the variable table generates; rerun with --update-model-description and commit it", page_path.display()));
        }
    }

    let fmu = dist.join(format!("{MODEL_NAME}.fmu"));
    let file = fs::File::create(&fmu).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", fmu.display())));
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let platforms: Vec<&str> = stripped.iter().map(|(p, _, _)| p.as_str()).collect();
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![("modelDescription.xml".into(), xml.as_bytes().to_vec(), 0o644)];
    for (platform, file, bytes) in stripped.iter() {
        eprintln!("build_fmu: binaries/{platform}/{file}: {} bytes (debug information in dist/debug/{file}.debug)", bytes.len());
        entries.push((format!("binaries/{platform}/{file}"), bytes.clone(), 0o755));
    }
    entries.push(("documentation/_main.html".into(), docs::page(&platforms).into_bytes(), 0o644));
    for (name, bytes, mode) in entries {
        zip.start_file(name.as_str(), options.unix_permissions(mode)).unwrap_or_else(|e| fail(e));
        zip.write_all(&bytes).unwrap_or_else(|e| fail(e));
    }
    zip.finish().unwrap_or_else(|e| fail(e));
    println!("{}", fmu.display());
}

/// The FMI 2.0 platforms this packager knows: folder, file name, and the objcopy that
/// reads that binary format.
const PLATFORMS: [(&str, &str, &str); 2] = [("linux64", "TrackedStation.so", "objcopy"), ("win64", "TrackedStation.dll", "x86_64-w64-mingw32-objcopy")];

/// Build the library for this host (x86_64 Linux): plain cargo, or cargo-zigbuild against
/// glibc 2.17 with `--portable`.
fn build_native(root: &Path, cargo: &str, target: &Path, portable: bool) -> PathBuf {
    let (args, so): (Vec<String>, PathBuf) = if portable {
        let dir = target.join("portable");
        (
            ["zigbuild", "--release", "--lib", "-p", "tracked_station", "--target", "x86_64-unknown-linux-gnu.2.17", "--target-dir"]
                .iter()
                .map(|s| s.to_string())
                .chain([dir.display().to_string()])
                .collect(),
            dir.join("x86_64-unknown-linux-gnu").join("release").join("libtracked_station.so"),
        )
    } else {
        (["build", "--release", "--lib", "-p", "tracked_station"].iter().map(|s| s.to_string()).collect(), target.join("release").join("libtracked_station.so"))
    };
    let status = Command::new(cargo).args(&args).current_dir(root).status().unwrap_or_else(|e| fail(format!("cannot run {cargo}: {e}")));
    if !status.success() {
        fail(format!("cargo {} failed", args[0]));
    }
    so
}

/// The binary at `path` without its debug information and symbol table, which go to
/// `debug` (with a `.gnu_debuglink` in the stripped binary that names it).
fn strip(objcopy: &str, path: &Path, debug: &Path, scratch: &Path) -> Vec<u8> {
    let tmp = scratch.join(".stripping");
    let run = |args: &[&std::ffi::OsStr]| {
        let status = Command::new(objcopy).args(args).status().unwrap_or_else(|e| fail(format!("cannot run {objcopy} (binutils) to strip {}: {e}", path.display())));
        if !status.success() {
            fail(format!("{objcopy} failed on {}", path.display()));
        }
    };
    run(&["--only-keep-debug".as_ref(), path.as_os_str(), debug.as_os_str()]);
    let link = format!("--add-gnu-debuglink={}", debug.display());
    run(&["--strip-all".as_ref(), link.as_ref(), path.as_os_str(), tmp.as_os_str()]);
    let bytes = fs::read(&tmp).unwrap_or_else(|e| fail(format!("cannot read {}: {e}", tmp.display())));
    let _ = fs::remove_file(&tmp);
    bytes
}
