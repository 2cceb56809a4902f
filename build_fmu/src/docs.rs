//! `documentation/_main.html`, written from the variable table.

use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::variables::{Kind, ENUMERATIONS, VARIABLES};
use tracked_station::physics::num::G;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A value in its display unit, as printf's %g: `-10°`, `110 bar`.
fn shown(x: f64, unit: Option<&str>, display: Option<&str>) -> String {
    match (unit, display) {
        (Some("rad"), Some("deg")) => format!("{}°", G(x.to_degrees())),
        (Some("Pa"), Some("bar")) => format!("{} bar", G(x / 1e5)),
        (Some(u), _) => format!("{} {u}", G(x)),
        (None, _) => G(x).to_string(),
    }
}

fn table(title: &str, causality: &str) -> String {
    let mut h = format!("<h2>{title}</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n");
    for v in VARIABLES.iter().filter(|v| v.causality() == causality) {
        let vr = v.vr;
        let ty = match v.kind {
            Kind::EnumParameter { declared_type, .. } => {
                let items = ENUMERATIONS.iter().find(|(n, _)| *n == declared_type).map(|(_, i)| *i).unwrap_or(&[]);
                let list: Vec<String> = items.iter().map(|(n, k, _)| format!("{n} = {k}")).collect();
                format!("enumeration ({})", list.join(", "))
            }
            _ => format!("{:?}", v.base_type()),
        };
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} (shown in {d})"),
            (Some(u), None) => u.to_string(),
            _ => String::new(),
        };
        let real = matches!(v.kind, Kind::RealParameter { .. } | Kind::RealInput { .. });
        let start = match (real, v.start()) {
            (true, Some(text)) => text.parse::<f64>().map(|x| shown(x, v.unit, v.display_unit)).unwrap_or(text),
            (_, s) => s.unwrap_or_default(),
        };
        let (lo, hi) = (v.min, v.max);
        let range = match (lo, hi) {
            (Some(a), Some(b)) if real => format!("{} … {}", shown(a, v.unit, v.display_unit), shown(b, v.unit, v.display_unit)),
            (Some(a), Some(b)) => format!("{a} … {b}"),
            _ => String::new(),
        };
        h += &format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(v.name),
            esc(&ty),
            esc(&unit),
            esc(&start),
            esc(&range),
            esc(v.description)
        );
    }
    h + "</table>\n"
}

/// The FMI 2.0 station's `documentation/_main.html`.
pub fn page(platforms: &[&str]) -> String {
    page_for(platforms)
}

/// The FMI 3.0 station's: the same page, in that version's function names.
pub fn page3(platforms: &[&str]) -> String {
    page_for(platforms)
        .replace("FMI 2.0 co-simulation and model exchange in one FMU", "FMI 3.0 co-simulation and model exchange in one FMU (the FMI 2.0 FMU carries the same binary)")
        .replace("fmi2ExitInitializationMode", "fmi3ExitInitializationMode")
        .replace("the fmi2SetupExperiment tolerance", "the tolerance given to fmi3EnterInitializationMode")
        .replace("<p>GUID ", "<p>Instantiation token ")
}

fn page_for(platforms: &[&str]) -> String {
    let mut h = String::from(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>TrackedStation FMU</title>
<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:left;vertical-align:top}code{white-space:nowrap}</style>
</head><body>
<h1>TrackedStation "#,
    );
    h += &format!("{}</h1>\n", tracked_station::fmi::fmi2::model_description::VERSION);
    h += r#"
<p>Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas
suspension unit (HSU), after Banerjee, Balamurugan and Krishnakumar, <i>Ride dynamics mathematical
model for a single station representation of tracked vehicle</i>, Journal of Terramechanics 53
(2014) 47&ndash;58. FMI 2.0 co-simulation and model exchange in one FMU; all values in SI units
(angles in rad, pressures in Pa, absolute).</p>
<p>Model exchange: 22 continuous states (<code>state.*</code>, with <code>der(state.*)</code>), 8 event
indicators (contact and stops engaged and clipped, the damper's direction with a 1e-6 m/s
hysteresis, the gas volume's floor at 1/1000 of the charge), and the road's features as time
events. Between events the branches of the force laws are held; each event is logged under
logEvents.</p>
<h2>Model</h2>
<ul>
<li>Plane model, x forward, z up, positions relative to the road-arm pivot P. Hull vertical
displacement <i>z</i> and arm angle <i>&theta;</i> (positive when the wheel swings down) are the
coordinates of the trailing-arm model (<code>model = trailingArm</code>).</li>
<li>HSU as a slider&ndash;crank: crank point B on the arm, cylinder pin A on the hull, strut length
l(&theta;) = |B &minus; A|. Polytropic gas spring charged at full rebound
(p = p<sub>c</sub>&middot;(V<sub>c</sub>/V)<sup>n</sup>, V = V<sub>c</sub> &minus; A<sub>p</sub>&middot;(l<sub>reb</sub> &minus; l)),
asymmetric viscous damper along the strut, rubber bump and rebound stops on &theta;, unilateral
track contact (the wheel can lift off).</li>
<li>Equations of motion from Lagrange's equations with the mass matrix
[[M, &minus;S&middot;cos&theta;], [&minus;S&middot;cos&theta;, J<sub>p</sub>]]. With <code>coupling = hullDriven</code>
the hull motion at P is an input (held at constant acceleration over a step) and the station
reports its loads on the hull (<code>hull.force</code>, <code>hull.forceX</code>, <code>hull.moment</code>).</li>
<li><code>model = equivalentVertical</code>: the classic 2-DOF quarter vehicle with the equivalent vertical
rate k<sub>eq</sub> and damping c<sub>eq</sub> derived from the trailing-arm kinematics at the static state.</li>
<li>The FMU starts at the static equilibrium computed at fmi2ExitInitializationMode.</li>
<li>Ride outputs: ISO 2631-1 Wk weighted acceleration, its r.m.s. and VDV; the vertical absorbed
power (6-watt criterion). Energy audit: mechanical energy + dissipated work &minus; external work
stays constant.</li>
<li>Solver: adaptive Dormand&ndash;Prince 5(4) driven by the fmi2SetupExperiment tolerance (else
<code>solver.relTol</code>), or RK4 at <code>solver.fixedStep</code>. Communication steps of any size.</li>
</ul>
"#;
    h += r#"<h2>Two results</h2>
<figure><img src="default_experiment.png" alt="the default experiment" style="max-width:100%"><figcaption>The default experiment: a 0.1 m &times; 1 m bump met at 5 m/s, HSU charged at 110 bar.</figcaption></figure>
<figure><img src="fig3_fmu_vs_mbd.png" alt="the FMU against the multibody model" style="max-width:100%"><figcaption>The FMU against an independent MuJoCo multibody model of the same station.</figcaption></figure>
"#;
    h += &platform_section(platforms);
    h += &table("Parameters", "parameter");
    h += &table("Inputs", "input");
    h += &table("Calculated parameters", "calculatedParameter");
    h += &table("Outputs", "output");
    h += "<p>Model Exchange's continuous states are the local variables <code>state.*</code> and their derivatives <code>der(state.*)</code> (22 each; docs/model.md §10 of the project).</p>\n";
    h += &format!("<p>GUID {}.</p>\n</body></html>\n", guid());
    h
}

/// What this FMU's binaries are and how each was tested (docs/platforms.md).
fn platform_section(platforms: &[&str]) -> String {
    let mut h = String::from("<h2>Platforms</h2>\n<table>\n<tr><th>platform</th><th>binary</th><th>tested</th></tr>\n");
    for p in platforms {
        let (binary, tested) = match *p {
            "linux64" | "x86_64-linux" => ("x86_64 Linux, glibc 2.17 or newer", "all test suites, natively"),
            "win64" | "x86_64-windows" => ("x86_64 Windows 7 or newer (MinGW-w64 build, system DLLs only)", "the Rust test suites and the bit-identity harness under Wine"),
            "aarch64-linux" => ("aarch64 Linux (glibc)", "the Rust test suites and the bit-identity harness under qemu-user"),
            _ => ("", ""),
        };
        h += &format!("<tr><td><code>{p}</code></td><td>{binary}</td><td>{tested}</td></tr>\n");
    }
    h + "</table>\n<p>The model computes its elementary functions itself (a pure-Rust libm), so every platform gives the same bits for the same inputs.</p>\n"
}

/// The FMI 3.0 hull's: the same page, in that version's words.
pub fn hull_page3(platforms: &[&str]) -> String {
    hull_page(platforms)
        .replace("FMI 2.0 co-simulation; SI units.", "FMI 3.0 co-simulation (the FMI 2.0 FMU carries the same binary); SI units.")
        .replace("<p>GUID ", "<p>Instantiation token ")
}

/// TrackedHull's `documentation/_main.html`, from its variable table.
pub fn hull_page(platforms: &[&str]) -> String {
    use tracked_hull::model_description::{guid, VERSION};
    use tracked_hull::variables::{all, default_hull, variable, Role};
    let h0 = default_hull();
    let mut h = format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>TrackedHull FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}}table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:.2em .5em;text-align:left;vertical-align:top}}code{{white-space:nowrap}}</style>
</head><body>
<h1>TrackedHull {VERSION}</h1>
<p>The rigid hull of a tracked vehicle in bounce and pitch (small angles), carried by up to
16 TrackedStation FMUs in <code>coupling = hullDriven</code>. FMI 2.0 co-simulation; SI units.</p>
<h2>Connections, per station k</h2>
<ul>
<li>station outputs <code>hull.force0</code>, <code>hull.forceX0</code>, <code>hull.moment0</code>,
<code>hull.forceSlope</code>, <code>hull.forceXSlope</code>, <code>hull.momentSlope</code> &rarr;
hull inputs <code>stationk.force0</code> &hellip; <code>stationk.momentSlope</code>;</li>
<li>hull outputs <code>stationk.zOut</code>, <code>stationk.vOut</code>, <code>stationk.aOut</code> &rarr;
station inputs <code>hull.zIn</code>, <code>hull.vIn</code>, <code>hull.aIn</code>.</li>
</ul>
<p>The station's loads on the hull are affine in its pivot's acceleration a:
F = F0 + D&middot;a (and likewise F<sub>x</sub>, M). The hull solves m&middot;z&#776; = &Sigma;F &minus; m&middot;g and
J&middot;&phi;&#776; = &Sigma;(x&middot;F &minus; z&middot;F<sub>x</sub> + M) with a = z&#776; + x&middot;&phi;&#776; substituted: the stations'
inertia enters exactly (added mass &minus;D), without iteration. With
<code>coupling.order</code> = 2 (the default) a step extends the loads along the line through
the last two communication points, as the stations extend their pivot's acceleration; with
1 both hold them over the step. The accelerations
(<code>hull.a</code>, <code>hull.pitchAcc</code>, <code>stationk.aOut</code>, <code>driver.a</code>) depend
directly on the inputs; positions and velocities do not.</p>
<p>Without the slopes (leave <code>stationk.*Slope</code> at 0 and connect <code>hull.force</code>,
<code>hull.forceX</code>, <code>hull.moment</code> to <code>stationk.force0</code>, &hellip;) this is the classic
explicit coupling, in which the stations' inertia reaches the hull one step late.</p>
<p>Default: 2 &times; 7 stations 0.78 m apart (stations 1&ndash;7 left, 8&ndash;14 right, front first),
pivots 0.6 m below the CG, {} kg of hull, the CG where the default stations balance in pitch.</p>
"#,
        G(h0.mass)
    );
    h += "<figure><img src=\"vehicle.png\" alt=\"the 14-station vehicle\" style=\"max-width:100%\"><figcaption>The 14-station vehicle over a bump and a random road (the fmpy master of the trackedstation package).</figcaption></figure>\n";
    h += "<h2>Platforms</h2>\n<p>";
    h += &platforms.iter().map(|p| format!("<code>{p}</code>")).collect::<Vec<_>>().join(", ");
    h += "</p>\n<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n";
    for v in all().filter_map(variable) {
        // one station's rows stand for all of them
        if matches!(v.role, Role::PivotX(k) | Role::PivotZ(k) | Role::Load(k, _) | Role::PivotMotion(k, _) if k > 0) {
            continue;
        }
        // the description's start, in the page's number format
        let start = match tracked_hull::model_description::start(&v) {
            Some(text) => text.parse::<f64>().map_or(text, |x| G(x).to_string()),
            None => String::new(),
        };
        let range = v.range.map(|(a, b)| format!("{} … {}", G(a), G(b))).unwrap_or_default();
        h += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.vr,
            v.role.causality(),
            v.unit.unwrap_or(""),
            esc(&start),
            esc(&range),
            esc(&v.description)
        );
    }
    h += "</table>\n<p>Stations 2 to 16 have the same variables as station 1, at value references 20 apart.</p>\n";
    h += &format!("<p>GUID {}.</p>\n</body></html>\n", guid());
    h
}
