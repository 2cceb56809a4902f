//! Packager: builds the release library and writes `dist/TrackedStation.fmu`.
//!
//! ```text
//! cargo run --release -p build_fmu                              # build and package
//! cargo run --release -p build_fmu -- --update-model-description  # also rewrite modelDescription/
//! cargo run --release -p build_fmu -- --portable   # link against glibc 2.17 with cargo-zigbuild
//! ```
//!
//! `--portable` needs `cargo-zigbuild` (crates.io) and `ziglang` (PyPI) on the PATH; the
//! binary then requires at most GLIBC_2.14 instead of GLIBC_2.34 (docs/reliability.md).
//!
//! The committed `modelDescription/modelDescription.xml` must equal what the variable table
//! generates; the packager refuses to package a drifted copy unless asked to update it.

mod docs;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use tracked_station::fmi::model_description::{model_description, MODEL_NAME};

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
    let status = Command::new(&cargo).args(&args).current_dir(&root).status().unwrap_or_else(|e| fail(format!("cannot run {cargo}: {e}")));
    if !status.success() {
        fail(format!("cargo {} failed", args[0]));
    }
    let binary = fs::read(&so).unwrap_or_else(|e| fail(format!("cannot read {}: {e}", so.display())));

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

    let dist = root.join("dist");
    fs::create_dir_all(&dist).unwrap_or_else(|e| fail(e));
    let fmu = dist.join(format!("{MODEL_NAME}.fmu"));
    let file = fs::File::create(&fmu).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", fmu.display())));
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let entries: [(String, Vec<u8>, u32); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes().to_vec(), 0o644),
        (format!("binaries/linux64/{MODEL_NAME}.so"), binary, 0o755),
        ("documentation/_main.html".into(), docs::page().into_bytes(), 0o644),
    ];
    for (name, bytes, mode) in entries {
        zip.start_file(name.as_str(), options.unix_permissions(mode)).unwrap_or_else(|e| fail(e));
        zip.write_all(&bytes).unwrap_or_else(|e| fail(e));
    }
    zip.finish().unwrap_or_else(|e| fail(e));
    println!("{}", fmu.display());
}
