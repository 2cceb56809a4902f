//! Packager: builds the release libraries and writes `dist/TrackedStation.fmu` (FMI 2.0),
//! `dist/TrackedStation-fmi3.fmu` (FMI 3.0: the same binary, which exports both versions'
//! functions), `dist/TrackedHull.fmu`, and `dist/TrackedStation-integers.fmu` (the station for
//! engines that ignore FMI 2.0 enumerations: the same binary, its enumerations declared as
//! Integer).
//!
//! ```text
//! cargo run --release -p build_fmu                              # build and package linux64
//! cargo run --release -p build_fmu -- --update-model-description  # also rewrite modelDescription/ and docs/variables.md
//! cargo run --release -p build_fmu -- --portable   # link against glibc 2.17 with cargo-zigbuild
//! cargo run --release -p build_fmu -- --binary linux64=a.so --binary win64=b.dll   # package these
//! cargo run --release -p build_fmu -- --binary TrackedHull:win64=c.dll ...         # (a model's; default TrackedStation)
//! cargo run --release -p build_fmu -- --binary aarch64-linux=d.so ...   # FMI 3.0 only (FMI 2.0 has no such folder)
//! cargo run --release -p build_fmu -- --out DIR    # write the FMUs (and debug/) to DIR instead of dist/
//! ```
//!
//! `--portable` needs `cargo-zigbuild` (crates.io) and `ziglang` (PyPI) on the PATH; the
//! binary then requires at most GLIBC_2.17 instead of GLIBC_2.34 (docs/platforms.md).
//! `--binary` packages binaries built elsewhere (`scripts/release.sh` builds them all).
//!
//! Every binary is stripped on the way in (`objcopy`, or `x86_64-w64-mingw32-objcopy` for
//! the DLL); its debug information goes to `dist/debug/` with a debug link to it.
//!
//! The committed `modelDescription/modelDescription.xml` (the station's) and
//! `modelDescription/TrackedHull.xml` must equal what the variable tables generate; the
//! packager refuses to package a drifted copy unless asked to update it.

mod docs;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use tracked_station::fmi::fmi2::model_description::{model_description, model_description_integer_enums, variables_markdown, MODEL_NAME};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

fn fail(msg: impl std::fmt::Display) -> ! {
    eprintln!("build_fmu: {msg}");
    std::process::exit(1);
}

/// The FMUs of the workspace: model identifier, the crate that builds its library, the
/// library's file stem, its model description, its committed copy, and its documentation.
struct Model {
    name: &'static str,
    /// the file in dist/
    fmu: &'static str,
    krate: &'static str,
    stem: &'static str,
    xml: fn() -> String,
    committed: &'static str,
    page: fn(&[&str]) -> String,
    /// figures from docs/figures/ that the page shows, copied into documentation/
    figures: &'static [&'static str],
    /// the FMI version: it names the platform folders
    fmi: u8,
}

/// The station page's figures: the default experiment, and the FMU against the multibody model.
const STATION_FIGURES: &[&str] = &["default_experiment.png", "fig3_fmu_vs_mbd.png"];

const MODELS: [Model; 5] = [
    Model {
        name: MODEL_NAME,
        fmu: "TrackedStation.fmu",
        krate: "tracked_station",
        stem: "tracked_station",
        xml: model_description,
        committed: "modelDescription/modelDescription.xml",
        page: docs::page,
        figures: STATION_FIGURES,
        fmi: 2,
    },
    // FMI 3.0: the same binary (it exports both versions' functions)
    Model {
        name: MODEL_NAME,
        fmu: "TrackedStation-fmi3.fmu",
        krate: "tracked_station",
        stem: "tracked_station",
        xml: tracked_station::fmi::fmi3::model_description::model_description,
        committed: "modelDescription/TrackedStation-fmi3.xml",
        page: docs::page3,
        figures: STATION_FIGURES,
        fmi: 3,
    },
    // the same binary, its enumerations declared as Integer (Flavour::IntegerEnums)
    Model {
        name: MODEL_NAME,
        fmu: "TrackedStation-integers.fmu",
        krate: "tracked_station",
        stem: "tracked_station",
        xml: model_description_integer_enums,
        committed: "modelDescription/TrackedStation-integers.xml",
        page: docs::page,
        figures: STATION_FIGURES,
        fmi: 2,
    },
    Model {
        name: tracked_hull::model_description::MODEL_NAME,
        fmu: "TrackedHull.fmu",
        krate: "tracked_hull_fmu",
        stem: "tracked_hull_fmu",
        xml: tracked_hull::model_description::model_description,
        committed: "modelDescription/TrackedHull.xml",
        page: docs::hull_page,
        figures: &["vehicle.png"],
        fmi: 2,
    },
    // FMI 3.0: the same binary (it exports both versions' functions)
    Model {
        name: tracked_hull::model_description::MODEL_NAME,
        fmu: "TrackedHull-fmi3.fmu",
        krate: "tracked_hull_fmu",
        stem: "tracked_hull_fmu",
        xml: tracked_hull::model_description::model_description_fmi3,
        committed: "modelDescription/TrackedHull-fmi3.xml",
        page: docs::hull_page3,
        figures: &["vehicle.png"],
        fmi: 3,
    },
];

/// Write `text` to `path` when asked, else fail if the committed copy has drifted.
fn check_committed(path: &Path, text: &str, update: bool) {
    if fs::read_to_string(path).unwrap_or_default() == text {
        return;
    }
    if update {
        fs::create_dir_all(path.parent().expect("a folder")).unwrap_or_else(|e| fail(e));
        fs::write(path, text).unwrap_or_else(|e| fail(e));
        eprintln!("build_fmu: updated {}", path.display());
    } else {
        fail(format!("{} differs from what the variable table generates; rerun with --update-model-description and commit it", path.display()));
    }
}

fn main() {
    let update = std::env::args().any(|a| a == "--update-model-description");
    let portable = std::env::args().any(|a| a == "--portable");
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = std::env::var("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|_| root.join("target"));
    // --binary [Model:]platform=path; the model defaults to TrackedStation
    let given: Vec<(String, String, PathBuf)> = std::env::args()
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0] == "--binary")
        .map(|w| {
            let (model, rest) = w[1].split_once(':').filter(|(m, _)| MODELS.iter().any(|x| x.name == *m)).unwrap_or((MODEL_NAME, w[1].as_str()));
            match rest.split_once('=') {
                Some((platform, path)) if PLATFORMS.iter().any(|p| p.key == platform) => (model.to_string(), platform.to_string(), PathBuf::from(path)),
                _ => {
                    fail(format!("--binary {}: expected [Model:]<platform>=<path>, Model one of TrackedStation, TrackedHull, platform one of linux64, win64, aarch64-linux", w[1]))
                }
            }
        })
        .collect();
    let native = if given.is_empty() { Some(build_native(&root, &cargo, &target, portable)) } else { None };
    // --out DIR writes the FMUs there instead of dist/ (the Python package's build does)
    let dist = std::env::args().collect::<Vec<_>>().windows(2).find(|w| w[0] == "--out").map_or_else(|| root.join("dist"), |w| PathBuf::from(&w[1]));
    let debug_dir = dist.join("debug");
    fs::create_dir_all(&debug_dir).unwrap_or_else(|e| fail(e));

    // each binary is stripped once: the FMUs that carry it carry the same bytes (objcopy
    // stamps a PE file with the time it writes it)
    let mut stripped: std::collections::HashMap<PathBuf, Vec<u8>> = std::collections::HashMap::new();
    // docs/variables.md, the station's table for readers
    check_committed(&root.join("docs").join("variables.md"), &variables_markdown(), update);
    for model in &MODELS {
        let binaries: Vec<(String, PathBuf)> = match &native {
            Some(dir) => vec![("linux64".to_string(), dir.join(format!("lib{}.so", model.stem)))],
            None => given.iter().filter(|(m, _, _)| m == model.name).map(|(_, p, path)| (p.clone(), path.clone())).collect(),
        };
        if binaries.is_empty() {
            continue;
        }
        let xml = (model.xml)();
        check_committed(&root.join(model.committed), &xml, update);
        let mut entries: Vec<(String, Vec<u8>, u32)> = vec![("modelDescription.xml".into(), xml.into_bytes(), 0o644)];
        let mut platforms = vec![];
        for (key, path) in &binaries {
            let platform = PLATFORMS.iter().find(|p| p.key == key).expect("known platform");
            // a platform this version has no folder for (aarch64 in FMI 2.0) is left out
            let Some(folder) = (if model.fmi == 3 { Some(platform.fmi3) } else { platform.fmi2 }) else {
                continue;
            };
            let file = format!("{}.{}", model.name, platform.ext);
            // aarch64's TrackedStation.so must not overwrite x86_64's debug information
            let debug = if platform.fmi2.is_some() { format!("{file}.debug") } else { format!("{file}.{key}.debug") };
            let bytes = stripped.entry(path.clone()).or_insert_with(|| strip(platform.objcopy, path, &debug_dir.join(&debug), &dist)).clone();
            eprintln!("build_fmu: {}: binaries/{folder}/{file}: {} bytes (debug information in {})", model.fmu, bytes.len(), debug_dir.join(&debug).display());
            entries.push((format!("binaries/{folder}/{file}"), bytes, 0o755));
            platforms.push(folder);
        }
        entries.push(("documentation/_main.html".into(), (model.page)(&platforms).into_bytes(), 0o644));
        for figure in model.figures {
            let path = root.join("docs").join("figures").join(figure);
            let bytes = fs::read(&path).unwrap_or_else(|e| fail(format!("cannot read {}: {e}", path.display())));
            entries.push((format!("documentation/{figure}"), bytes, 0o644));
        }
        let fmu = dist.join(model.fmu);
        let file = fs::File::create(&fmu).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", fmu.display())));
        let mut zip = zip::ZipWriter::new(file);
        let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
        for (name, bytes, mode) in entries {
            zip.start_file(name.as_str(), options.unix_permissions(mode)).unwrap_or_else(|e| fail(e));
            zip.write_all(&bytes).unwrap_or_else(|e| fail(e));
        }
        zip.finish().unwrap_or_else(|e| fail(e));
        println!("{}", fmu.display());
    }
}

/// A platform this packager knows: its name in `--binary`, the binary's extension, the
/// objcopy that reads its format, and its folder in FMI 2.0 (if it has one) and FMI 3.0.
struct Platform {
    key: &'static str,
    ext: &'static str,
    objcopy: &'static str,
    fmi2: Option<&'static str>,
    fmi3: &'static str,
}

const PLATFORMS: [Platform; 3] = [
    Platform { key: "linux64", ext: "so", objcopy: "objcopy", fmi2: Some("linux64"), fmi3: "x86_64-linux" },
    Platform { key: "win64", ext: "dll", objcopy: "x86_64-w64-mingw32-objcopy", fmi2: Some("win64"), fmi3: "x86_64-windows" },
    Platform { key: "aarch64-linux", ext: "so", objcopy: "aarch64-linux-gnu-objcopy", fmi2: None, fmi3: "aarch64-linux" },
];

/// Build the libraries for this host (x86_64 Linux): plain cargo, or cargo-zigbuild against
/// glibc 2.17 with `--portable`. Returns the folder that holds them.
fn build_native(root: &Path, cargo: &str, target: &Path, portable: bool) -> PathBuf {
    let mut args: Vec<String> = vec![if portable { "zigbuild" } else { "build" }.into(), "--release".into(), "--lib".into()];
    for m in &MODELS {
        args.extend(["-p".to_string(), m.krate.to_string()]);
    }
    let dir = if portable {
        let dir = target.join("portable");
        args.extend(["--target".to_string(), "x86_64-unknown-linux-gnu.2.17".to_string(), "--target-dir".to_string(), dir.display().to_string()]);
        dir.join("x86_64-unknown-linux-gnu").join("release")
    } else {
        target.join("release")
    };
    let status = Command::new(cargo).args(&args).current_dir(root).status().unwrap_or_else(|e| fail(format!("cannot run {cargo}: {e}")));
    if !status.success() {
        fail(format!("cargo {} failed", args[0]));
    }
    dir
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
