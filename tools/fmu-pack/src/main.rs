//! fmu-pack: builds the release cdylib of rotor-airloads for a blade/segment configuration,
//! writes modelDescription.xml and documentation/index.html from the variable table, copies
//! resources/ and zips everything into an FMI 2.0 .fmu (fmi-conventions.md §8).
//!
//! `cargo run --release -p fmu-pack [-- --blades N --segments M --structural-inputs --blade FILE
//! --out PATH --fmi-version 2|3]`: FMI 2.0 (the default) or FMI 3.0, from the one variable table
//! and the one library (which exports both C APIs).
//! Same inputs give a byte-identical FMU: entries are sorted, timestamps and permissions fixed,
//! and generationDateAndTime comes from SOURCE_DATE_EPOCH or the version's fixed date.

use rotor_airloads::fmi2::model::{load_blade, resolve_resource};
use rotor_airloads::fmi2::model_description::{
    documentation_html, model_description_xml, GENERATION_DATE, MODEL_IDENTIFIER,
};
use rotor_airloads::fmi2::variables::Config;
use rotor_airloads::fmi3::model_description as md3;
use rotor_airloads::rotor::BladeDefinition;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The glibc an FMU binary should load on: 2.17 covers RHEL/CentOS 7 onwards, Ubuntu 14.04
/// onwards and the HIL and simulation hosts on long-term distributions.
const DEFAULT_GLIBC: &str = "2.17";

const USAGE: &str =
    "usage: fmu-pack [--blades N] [--segments M] [--structural-inputs] [--blade FILE] [--out PATH] [--xml-only]
                [--fmi-version 2|3]
  --blades N      number of blades (default 4)
  --segments M    segments per blade (default 10)
  --structural-inputs
                  add the per-segment inputs twist_elastic[q,j], twist_rate[q,j], v_normal[q,j]
                  and v_inplane[q,j] for coupling to a structural blade model
  --blade FILE    a blade definition (CSV, README \"Your own blade\"): copied into the FMU's
                  resources/blades/ with the airfoil tables and stall sets it names (each looked
                  for beside FILE, then in the shipped resources/), and made the start value
                  of blade_file
  --out PATH      output .fmu (default target/fmu/RotorAirloads.fmu, with --fmi-version 3
                  target/fmu/RotorAirloads-fmi3.fmu)
  --fmi-version V 2 (default): FMI 2.0 Co-Simulation, scalar variables CL[q,j];
                  3: FMI 3.0 Co-Simulation, array variables CL of shape n_blades x n_segments
  --xml-only      only (re)write modelDescription/modelDescription.xml of the default build
                  (modelDescription/modelDescription-fmi3.xml with --fmi-version 3)
  --glibc X.Y     oldest glibc the Linux x86-64 binary must load on (default 2.17: RHEL 7/8/9,
                  Ubuntu 18.04+); built with cargo-zigbuild (tools/setup-venv.sh installs it)
  --native        build with this machine's linker instead (the binary then needs this
                  machine's glibc or newer)
  --extra DIR     also copy the files of DIR into the FMU's documentation/ (regression files)";

/// The FMI version of the package (the library exports both C APIs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Version {
    Fmi2,
    Fmi3,
}

#[derive(Clone)]
struct Args {
    config: Config,
    version: Version,
    out: Option<PathBuf>,
    xml_only: bool,
    extra: Vec<PathBuf>,
    linker: Linker,
    blade: Option<PathBuf>,
}

/// How the Linux library is linked: against an old glibc baseline with zig (portable), or with
/// the host toolchain.
#[derive(Debug, Clone)]
enum Linker {
    Zig { glibc: String },
    Native,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        config: Config::DEFAULT,
        version: Version::Fmi2,
        out: None,
        xml_only: false,
        extra: Vec::new(),
        blade: None,
        linker: Linker::Zig {
            glibc: DEFAULT_GLIBC.to_string(),
        },
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = |name: &str| it.next().ok_or_else(|| format!("{name} needs a value"));
        match flag.as_str() {
            "--blades" | "--segments" => {
                let v = value(&flag)?;
                let n: usize = v
                    .parse()
                    .ok()
                    .filter(|&n| (1..=64).contains(&n))
                    .ok_or_else(|| format!("{flag} {v}: expected an integer 1..64"))?;
                if flag == "--blades" {
                    a.config.n_blades = n;
                } else {
                    a.config.n_segments = n;
                }
            }
            "--structural-inputs" => a.config.structural_inputs = true,
            "--fmi-version" => {
                a.version = match value("--fmi-version")?.as_str() {
                    "2" | "2.0" => Version::Fmi2,
                    "3" | "3.0" => Version::Fmi3,
                    v => return Err(format!("--fmi-version {v}: expected 2 or 3")),
                }
            }
            "--out" => a.out = Some(PathBuf::from(value("--out")?)),
            "--extra" => a.extra.push(PathBuf::from(value("--extra")?)),
            "--blade" => a.blade = Some(PathBuf::from(value("--blade")?)),
            "--xml-only" => a.xml_only = true,
            "--native" => a.linker = Linker::Native,
            "--glibc" => {
                let v = value("--glibc")?;
                let ok = v.split_once('.').is_some_and(|(a, b)| {
                    a == "2" && !b.is_empty() && b.chars().all(|c| c.is_ascii_digit())
                });
                if !ok {
                    return Err(format!("--glibc {v}: expected a version 2.N, e.g. 2.17"));
                }
                a.linker = Linker::Zig { glibc: v };
            }
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => return Err(format!("unknown argument '{other}'\n{USAGE}")),
        }
    }
    Ok(a)
}

/// YYYY-MM-DDThh:mm:ssZ from Unix seconds (civil-from-days, proleptic Gregorian).
fn iso_date(secs: i64) -> String {
    let days = secs.div_euclid(86_400);
    let rem = secs.rem_euclid(86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

fn generation_date() -> String {
    std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .map(iso_date)
        .unwrap_or_else(|| GENERATION_DATE.to_string())
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("workspace root")
}

/// `cargo-zigbuild` on PATH or in the project venv (`tools/setup-venv.sh` installs it with the
/// `ziglang` package, both from PyPI).
fn find_zigbuild(root: &Path) -> Option<PathBuf> {
    let venv = root.join(".venv").join("bin");
    std::env::var_os("PATH")
        .map(|p| std::env::split_paths(&p).collect::<Vec<_>>())
        .unwrap_or_default()
        .into_iter()
        .chain([venv])
        .map(|d| d.join("cargo-zigbuild"))
        .find(|p| p.is_file())
}

/// Builds the cdylib for `config` in its own target directory (the counts are compile-time
/// constants of the library), returns the path of the shared library.
///
/// On Linux x86-64 the library is linked with zig against an old glibc (`--glibc`, default
/// 2.17), so the FMU loads on the long-term distributions where Simulink, Dymola and HIL rigs
/// run; a native link would require this machine's glibc (2.35 here). Without cargo-zigbuild it
/// falls back to the native link and says so.
fn build_library(root: &Path, config: Config, linker: &Linker) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = root.join("target").join("fmu-build");
    eprintln!(
        "fmu-pack: building the release library for {} blades x {} segments{}",
        config.n_blades,
        config.n_segments,
        if config.structural_inputs {
            " with structural inputs"
        } else {
            ""
        }
    );
    let portable = cfg!(all(target_os = "linux", target_arch = "x86_64"));
    let zig = match linker {
        Linker::Zig { glibc } if portable => match find_zigbuild(root) {
            Some(z) => Some((z, glibc.clone())),
            None => {
                eprintln!(
                    "fmu-pack: WARNING: cargo-zigbuild not found (on PATH or in .venv/bin; \
                     tools/setup-venv.sh installs it). Falling back to the native linker: the \
                     FMU binary will need this machine's glibc or newer and will not load on \
                     older distributions (RHEL 8, Ubuntu 20.04). Pass --native to build this \
                     way on purpose."
                );
                None
            }
        },
        _ => None,
    };
    let mut cmd = match &zig {
        Some((z, glibc)) => {
            let mut c = Command::new(z);
            c.arg("zigbuild");
            // zig itself comes from the `ziglang` package of the same venv (`python3 -m
            // ziglang`): put that venv first on PATH.
            let bin = z.parent().unwrap_or(Path::new(".")).to_path_buf();
            let path = std::env::var_os("PATH").unwrap_or_default();
            let paths = std::iter::once(bin).chain(std::env::split_paths(&path));
            c.env(
                "PATH",
                std::env::join_paths(paths).map_err(|e| e.to_string())?,
            );
            c.env("CARGO", &cargo);
            c.args(["--target", &format!("x86_64-unknown-linux-gnu.{glibc}")]);
            eprintln!(
                "fmu-pack: linking with zig against glibc {glibc} ({})",
                z.display()
            );
            c
        }
        None => {
            let mut c = Command::new(&cargo);
            c.arg("build");
            c
        }
    };
    let status = cmd
        .current_dir(root)
        .args(["--release", "--lib", "-p", "rotor-airloads", "--target-dir"])
        .arg(&target)
        .env("ROTOR_AIRLOADS_BLADES", config.n_blades.to_string())
        .env("ROTOR_AIRLOADS_SEGMENTS", config.n_segments.to_string())
        .env("ROTOR_AIRLOADS_BLADE_FILE", config.blade_file)
        .env(
            "ROTOR_AIRLOADS_STRUCTURAL",
            if config.structural_inputs { "1" } else { "0" },
        )
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("cargo build of the library failed".into());
    }
    let (prefix, ext) = platform_lib();
    let dir = match zig {
        Some(_) => target.join("x86_64-unknown-linux-gnu").join("release"),
        None => target.join("release"),
    };
    let lib = dir.join(format!("{prefix}rotor_airloads.{ext}"));
    if !lib.exists() {
        return Err(format!("built library not found at {}", lib.display()));
    }
    Ok(lib)
}

/// (library prefix, extension) and the FMI platform folder of this host.
fn platform_lib() -> (&'static str, &'static str) {
    if cfg!(target_os = "windows") {
        ("", "dll")
    } else if cfg!(target_os = "macos") {
        ("lib", "dylib")
    } else {
        ("lib", "so")
    }
}

/// FMI 3.0's platform tuple (`<arch>-<os>`, FMI 3.0 §2.5.1.1).
fn platform_dir3() -> String {
    let os = match std::env::consts::OS {
        "macos" => "darwin",
        os => os,
    };
    format!("{}-{os}", std::env::consts::ARCH)
}

fn platform_dir() -> &'static str {
    if cfg!(target_os = "windows") {
        "win64"
    } else if cfg!(target_os = "macos") {
        "darwin64"
    } else {
        // The fmi crate and fmpy look in linux64 also on aarch64 Linux (conventions §8).
        "linux64"
    }
}

/// Every file under `dir`, relative, sorted, skipping hidden files.
fn files_under(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(|e| format!("{}: {e}", d.display()))?;
        for e in entries {
            let e = e.map_err(|e| e.to_string())?;
            let p = e.path();
            let name = e.file_name();
            if name.to_string_lossy().starts_with('.') {
                continue;
            }
            let ft = e.file_type().map_err(|e| e.to_string())?;
            if ft.is_dir() {
                stack.push(p);
            } else if ft.is_file() {
                out.push(p.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    out.sort();
    Ok(out)
}

fn zip_path(p: &Path) -> String {
    p.components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join("/")
}

/// The resources of the FMU (path inside resources/ → contents): the shipped resources/, and a
/// user's blade file with the tables it names, each found beside the blade file or else in the
/// shipped folder; checked by loading the blade as the FMU will. Returns the blade's path
/// inside resources/ (the start value of blade_file).
fn resources_with_blade(
    root: &Path,
    blade: Option<&Path>,
    res: &mut BTreeMap<String, Vec<u8>>,
) -> Result<Option<String>, String> {
    let shipped = root.join("resources");
    for f in files_under(&shipped)? {
        let data = std::fs::read(shipped.join(&f)).map_err(|e| format!("{}: {e}", f.display()))?;
        res.insert(zip_path(&f), data);
    }
    let Some(blade) = blade else { return Ok(None) };
    let text =
        std::fs::read_to_string(blade).map_err(|e| format!("--blade {}: {e}", blade.display()))?;
    let name = blade
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| format!("--blade {}: not a file name", blade.display()))?;
    let def = BladeDefinition::parse(&name, &text)?;
    let beside = blade.parent().unwrap_or(Path::new("."));
    for t in def.airfoils.iter().chain(&def.stall_sets) {
        // The names must be paths inside resources/ (as the FMU will resolve them).
        resolve_resource(Some(Path::new(".")), "a table of the blade file", t)?;
        let here = beside.join(t);
        let from = if here.is_file() {
            here
        } else {
            shipped.join(t)
        };
        let data = std::fs::read(&from).map_err(|_| {
            format!(
                "{name}: table '{t}' found neither beside the blade file ({}) nor in {}",
                beside.join(t).display(),
                shipped.display()
            )
        })?;
        res.insert(t.clone(), data);
    }
    let inside = format!("blades/{name}");
    res.insert(inside.clone(), text.into_bytes());
    // Load it as the FMU will, from a copy of the resources folder.
    let check = root.join("target").join("fmu-pack-check");
    let _ = std::fs::remove_dir_all(&check);
    for (p, data) in res.iter() {
        let f = check.join(p);
        if let Some(d) = f.parent() {
            std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
        }
        std::fs::write(&f, data).map_err(|e| format!("{}: {e}", f.display()))?;
    }
    load_blade(Some(&check), &inside, None)?;
    let _ = std::fs::remove_dir_all(&check);
    Ok(Some(inside))
}

fn pack(args: &Args) -> Result<PathBuf, String> {
    let root = workspace_root();
    let date = generation_date();
    let mut resources = BTreeMap::new();
    let mut config = args.config;
    if let Some(inside) = resources_with_blade(&root, args.blade.as_deref(), &mut resources)? {
        // A 'static string for the configuration (one per run of the tool).
        config.blade_file = Box::leak(inside.into_boxed_str());
        eprintln!("fmu-pack: blade_file starts as '{}'", config.blade_file);
    }
    let args = &Args {
        config,
        ..args.clone()
    };
    let v3 = args.version == Version::Fmi3;
    let xml = if v3 {
        md3::model_description_xml(args.config, &date)
    } else {
        model_description_xml(args.config, &date)
    };
    if args.xml_only {
        let (p, text) = if v3 {
            (
                root.join("modelDescription/modelDescription-fmi3.xml"),
                md3::model_description_xml(Config::DEFAULT, GENERATION_DATE),
            )
        } else {
            (
                root.join("modelDescription/modelDescription.xml"),
                model_description_xml(Config::DEFAULT, GENERATION_DATE),
            )
        };
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        eprintln!("fmu-pack: wrote {}", p.display());
        return Ok(p);
    }
    let lib = build_library(&root, args.config, &args.linker)?;
    let out = args.out.clone().unwrap_or_else(|| {
        let suffix = if v3 { "-fmi3" } else { "" };
        root.join("target/fmu")
            .join(format!("{MODEL_IDENTIFIER}{suffix}.fmu"))
    });
    if let Some(parent) = out.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    // (name in the zip, contents, unix mode)
    let mut entries: Vec<(String, Vec<u8>, u32)> = Vec::new();
    entries.push(("modelDescription.xml".into(), xml.into_bytes(), 0o644));
    let (_, ext) = platform_lib();
    let bin = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    let platform = if v3 {
        platform_dir3()
    } else {
        platform_dir().to_string()
    };
    entries.push((
        format!("binaries/{platform}/{MODEL_IDENTIFIER}.{ext}"),
        bin,
        0o755,
    ));
    let html = if v3 {
        md3::documentation_html(args.config)
    } else {
        documentation_html(args.config)
    };
    entries.push(("documentation/index.html".into(), html.into_bytes(), 0o644));
    for (f, data) in resources {
        entries.push((format!("resources/{f}"), data, 0o644));
    }
    // FMI cross-check regression files (RotorAirloads_in.csv, _ref.csv, _ref.opt) travel in
    // documentation/ so users can regression-test the FMU in their own CI.
    let cross = root.join("crosscheck");
    if cross.is_dir() {
        for f in files_under(&cross)? {
            let data =
                std::fs::read(cross.join(&f)).map_err(|e| format!("{}: {e}", f.display()))?;
            entries.push((format!("documentation/{}", zip_path(&f)), data, 0o644));
        }
    }
    for dir in &args.extra {
        for f in files_under(dir)? {
            let data = std::fs::read(dir.join(&f)).map_err(|e| format!("{}: {e}", f.display()))?;
            entries.push((format!("documentation/{}", zip_path(&f)), data, 0o644));
        }
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, data, mode) in entries {
        let opts = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .large_file(false)
            .last_modified_time(DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(&data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("fmu-pack: {e}");
            return ExitCode::from(2);
        }
    };
    match pack(&args) {
        Ok(p) => {
            println!("{}", p.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-pack: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::iso_date;

    #[test]
    fn dates() {
        assert_eq!(iso_date(0), "1970-01-01T00:00:00Z");
        assert_eq!(iso_date(1_765_584_000), "2025-12-13T00:00:00Z");
        assert_eq!(iso_date(951_782_400), "2000-02-29T00:00:00Z");
    }
}
