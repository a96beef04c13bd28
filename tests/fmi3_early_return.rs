//! FMI 3.0 early return and intermediate update through the C ABI: fmi3InstantiateCoSimulation
//! with `earlyReturnAllowed` and an intermediateUpdate callback, fmi3DoStep with its
//! out-arguments. The oracles: the internal step grid the azimuth bound sets (n = ⌈Ω h /
//! max_azimuth_step⌉ steps of h/n), the run without a callback (bitwise), and the FMI 3.0
//! rules (the flags of each call, `earlyReturn`, `lastSuccessfulTime` at the boundary).

mod common;
use common::capi::{Fmu, FORWARD_FLIGHT};
use rotor_airloads::fmi2::ffi::fmi2OK;
use std::cell::RefCell;

/// One call of the intermediateUpdate callback, as the FMU made it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Call {
    time: f64,
    set_requested: bool,
    get_allowed: bool,
    step_finished: bool,
    can_return_early: bool,
}

/// What the callback does: request an early return at its `request_at`-th call (counted from
/// 1 over the whole run), with `return_time` as earlyReturnTime (None: left as the FMU set it).
#[derive(Default)]
struct Plan {
    request_at: Option<usize>,
    return_time: Option<f64>,
    calls: Vec<Call>,
}

thread_local! {
    // Each test runs in its own thread and the FMU calls back in the caller's thread.
    static PLAN: RefCell<Plan> = RefCell::new(Plan::default());
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn intermediate_update(
    _env: *mut std::ffi::c_void,
    time: f64,
    set_requested: bool,
    get_allowed: bool,
    step_finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
) {
    PLAN.with(|p| {
        let mut p = p.borrow_mut();
        p.calls.push(Call {
            time,
            set_requested,
            get_allowed,
            step_finished,
            can_return_early,
        });
        if p.request_at == Some(p.calls.len()) {
            // SAFETY: the FMU passes two writable out-pointers for the call.
            unsafe {
                *early_return_requested = true;
                if let Some(t) = p.return_time {
                    *early_return_time = t;
                }
            }
        }
    });
}

fn plan(request_at: Option<usize>, return_time: Option<f64>) {
    PLAN.with(|p| {
        *p.borrow_mut() = Plan {
            request_at,
            return_time,
            calls: Vec::new(),
        }
    });
}

fn calls() -> Vec<Call> {
    PLAN.with(|p| p.borrow().calls.clone())
}

/// A communication step of 2⁻⁸ s and a maximum azimuth step of 0.055 rad: at Ω = 221.27 rad/s
/// the azimuth bound is Ω h / 0.055 = 15.7, so n = 16 internal steps of 2⁻¹² s (the inflow and
/// stall bounds stay below it in this case: the call count checks it). Every boundary
/// t + k·h/16 and every remainder h − k·h/16 is then a binary fraction computed exactly.
const H: f64 = 1.0 / 256.0;
const MAX_AZIMUTH_STEP: f64 = 0.055;
const OMEGA: f64 = 221.27;

fn n_internal() -> usize {
    (OMEGA * H / MAX_AZIMUTH_STEP).ceil() as usize
}

fn start(f: &Fmu) {
    let mut values = FORWARD_FLIGHT.to_vec();
    values.push(("max_azimuth_step", MAX_AZIMUTH_STEP));
    values.push(("Omega", OMEGA));
    f.init(&values);
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Every Real after each of `n` steps of H from t = 0, without any callback.
fn reference(n: usize) -> Vec<Vec<u64>> {
    let f = Fmu::new3_intermediate("reference", false, None);
    start(&f);
    (0..n)
        .map(|k| {
            let (st, early, last) = f.step3(k as f64 * H, H);
            assert_eq!((st, early, last), (fmi2OK, false, (k + 1) as f64 * H));
            bits(&f.all_reals())
        })
        .collect()
}

/// A callback that never asks for anything is told every internal step boundary, with the
/// flags of an FMU that has no intermediate variables and may return early, and the results
/// are bitwise those without a callback.
#[test]
fn a_callback_that_never_requests_changes_nothing_and_sees_every_boundary() {
    let steps = 4;
    let want = reference(steps);
    plan(None, None);
    let f = Fmu::new3_intermediate("never", true, Some(intermediate_update));
    start(&f);
    let n = n_internal();
    assert_eq!(n, 16);
    for (k, want) in want.iter().enumerate() {
        let t = k as f64 * H;
        let before = calls().len();
        let (st, early, last) = f.step3(t, H);
        assert_eq!((st, early, last), (fmi2OK, false, t + H));
        assert_eq!(&bits(&f.all_reals()), want, "step {k}");
        let seen = &calls()[before..];
        // The boundaries strictly inside the step, on the grid h/n (exact binary fractions).
        let times: Vec<f64> = seen.iter().map(|c| c.time).collect();
        let grid: Vec<f64> = (1..n).map(|j| t + j as f64 * H / n as f64).collect();
        assert_eq!(times, grid, "step {k}");
        for c in seen {
            assert_eq!(
                (
                    c.set_requested,
                    c.get_allowed,
                    c.step_finished,
                    c.can_return_early
                ),
                (false, false, true, true)
            );
        }
    }
}

/// An early return requested at the k-th boundary of a step ends it there: fmi3OK with
/// `earlyReturn`, `lastSuccessfulTime` and the FMU time at that boundary. The step from there to
/// the communication point then gives bitwise the uninterrupted run's results, there and at
/// every later step.
///
/// Why bitwise: the early-returned state is the step of k·h/16 from t, whose k internal steps
/// are of (k·h/16)/k = h/16 exactly; the rest is a step of h − k·h/16, whose 16 − k internal
/// steps are of h/16 exactly too (Ω(16−k)h/16/0.055 = (16−k)·0.98, so the azimuth bound gives
/// 16 − k); the inputs do not change, so neither step restarts the integrator's history; the
/// azimuth stays below 2π inside the step (t = H: from 0.86 to 1.73 rad), so keeping it in
/// [0, 2π) at the early return changes no bit; and the first evaluation of the rest comes from
/// the cache the early return filled, which holds the same evaluation. On another grid (h/n not
/// a binary fraction, or a step across 2π) the two runs agree to rounding only.
#[test]
fn an_early_return_stops_at_the_boundary_and_the_rest_of_the_step_continues_bitwise() {
    let steps = 4;
    let want = reference(steps);
    let n = n_internal();
    let k = 5;
    // The second step (from t = H): its k-th boundary is call (n − 1) + k.
    plan(Some(n - 1 + k), None);
    let f = Fmu::new3_intermediate("early", true, Some(intermediate_update));
    start(&f);
    assert_eq!(f.step3(0.0, H), (fmi2OK, false, H));
    let boundary = H + k as f64 * H / n as f64;
    let (st, early, last) = f.step3(H, H);
    assert_eq!((st, early), (fmi2OK, true), "{:?}", f.messages());
    assert_eq!(last, boundary);
    assert_eq!(calls().last().unwrap().time, boundary);
    assert_eq!(
        calls().len(),
        n - 1 + k,
        "no boundary told after the request"
    );
    assert_eq!(f.time(), boundary);
    // The state there is that of a plain step to the boundary.
    let direct = Fmu::new3_intermediate("direct", false, None);
    start(&direct);
    assert_eq!(direct.step3(0.0, H).0, fmi2OK);
    assert_eq!(direct.step3(H, boundary - H), (fmi2OK, false, boundary));
    assert_eq!(bits(&f.all_reals()), bits(&direct.all_reals()));
    // The rest of the step, then the run goes on.
    let (st, early, last) = f.step3(last, 2.0 * H - last);
    assert_eq!((st, early, last), (fmi2OK, false, 2.0 * H));
    assert_eq!(bits(&f.all_reals()), want[1], "at the communication point");
    for (j, want) in want.iter().enumerate().skip(2) {
        assert_eq!(
            f.step3(j as f64 * H, H),
            (fmi2OK, false, (j + 1) as f64 * H)
        );
        assert_eq!(&bits(&f.all_reals()), want, "step {j}");
    }
}

/// earlyReturnTime: between two boundaries the step ends at the last boundary before it; at or
/// past the communication point the whole step is taken (no early return); before the boundary
/// of the request, at that boundary.
#[test]
fn the_early_return_time_chooses_the_boundary() {
    let n = n_internal() as f64;
    let dt = H / n;
    for (request_at, return_time, want_end) in [
        (3, 7.5 * dt, Some(7.0 * dt)),
        (3, H, None),
        (3, 10.0 * H, None),
        (3, 0.5 * dt, Some(3.0 * dt)),
        (3, f64::NAN, Some(3.0 * dt)),
        (15, 15.999 * dt, Some(15.0 * dt)),
    ] {
        plan(Some(request_at), Some(return_time));
        let f = Fmu::new3_intermediate("time", true, Some(intermediate_update));
        start(&f);
        let (st, early, last) = f.step3(0.0, H);
        assert_eq!(st, fmi2OK, "{:?}", f.messages());
        assert_eq!(
            (early, last),
            (want_end.is_some(), want_end.unwrap_or(H)),
            "earlyReturnTime {return_time}"
        );
    }
}

/// Without `earlyReturnAllowed` the callback is still told the boundaries, with
/// canReturnEarly = false, and a request is not honoured: the step lands on the communication
/// point, bitwise as without a callback.
#[test]
fn without_early_return_allowed_a_request_is_not_honoured() {
    let want = reference(2);
    plan(Some(4), None);
    let f = Fmu::new3_intermediate("not allowed", false, Some(intermediate_update));
    start(&f);
    for (k, want) in want.iter().enumerate() {
        assert_eq!(
            f.step3(k as f64 * H, H),
            (fmi2OK, false, (k + 1) as f64 * H)
        );
        assert_eq!(&bits(&f.all_reals()), want);
    }
    assert_eq!(calls().len(), 2 * (n_internal() - 1));
    assert!(calls().iter().all(|c| !c.can_return_early));
}

/// The model description declares what the FMU does: it calls intermediateUpdate and returns
/// early when asked there, never on its own.
#[test]
fn the_model_description_declares_intermediate_update_and_early_return() {
    use fmi::schema::fmi3::Fmi3ModelDescription;
    use rotor_airloads::fmi2::variables::Config;
    let xml = rotor_airloads::fmi3::model_description::model_description_xml(
        Config::built_in(),
        "2026-12-13T00:00:00Z",
    );
    let md: Fmi3ModelDescription = fmi::schema::deserialize(&xml).expect("fmi-schema");
    let cs = md.co_simulation.expect("CoSimulation");
    assert_eq!(cs.provides_intermediate_update, Some(true));
    assert_eq!(cs.can_return_early_after_intermediate_update, Some(true));
    assert_ne!(cs.might_return_early_from_do_step, Some(true));
}

thread_local! {
    /// The instance a re-entering callback calls, and the status each call got.
    static REENTER: RefCell<(usize, Vec<u32>)> = const { RefCell::new((0, Vec::new())) };
}

/// A callback that ignores `intermediateVariableGetAllowed = false` and calls fmi3GetFloat64
/// on the instance that is in fmi3DoStep.
#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn reentering_update(
    _env: *mut std::ffi::c_void,
    _time: f64,
    _set_requested: bool,
    _get_allowed: bool,
    _step_finished: bool,
    _can_return_early: bool,
    _early_return_requested: *mut bool,
    _early_return_time: *mut f64,
) {
    REENTER.with(|r| {
        let mut r = r.borrow_mut();
        let (vr, mut x) = (0u32, 0.0);
        let st = rotor_airloads::fmi3::exports::fmi3GetFloat64(
            r.0 as *mut std::ffi::c_void,
            &vr,
            1,
            &mut x,
            1,
        );
        r.1.push(st);
    });
}

/// A call into the FMU from inside intermediateUpdate is refused (the instance is busy in
/// fmi3DoStep: fmi3Error, no deadlock, nothing read), and the step completes as without a
/// callback.
#[test]
fn a_call_into_the_fmu_from_the_callback_is_refused() {
    let want = reference(1);
    let f = Fmu::new3_intermediate("reenter", true, Some(reentering_update));
    start(&f);
    REENTER.with(|r| *r.borrow_mut() = (f.c as usize, Vec::new()));
    assert_eq!(f.step3(0.0, H), (fmi2OK, false, H));
    assert_eq!(bits(&f.all_reals()), want[0]);
    let statuses = REENTER.with(|r| r.borrow().1.clone());
    assert_eq!(statuses.len(), n_internal() - 1);
    assert!(statuses
        .iter()
        .all(|&s| s == rotor_airloads::fmi2::ffi::fmi2Error));
}

/// requiredIntermediateVariables must name variables with intermediateUpdate="true"; this FMU
/// has none, so a non-empty list is refused at instantiation (NULL).
#[test]
fn required_intermediate_variables_are_refused() {
    use rotor_airloads::fmi2::variables::Config;
    use std::ffi::CString;
    let name = CString::new("required").unwrap();
    let token = CString::new(
        rotor_airloads::fmi3::model_description::instantiation_token(Config::built_in()),
    )
    .unwrap();
    let res = CString::new(common::capi::resource_path()).unwrap();
    let vr = [0u32];
    let make = |vrs: &[u32]| {
        rotor_airloads::fmi3::exports::fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            res.as_ptr(),
            false,
            false,
            false,
            true,
            vrs.as_ptr(),
            vrs.len(),
            std::ptr::null_mut(),
            None,
            Some(intermediate_update),
        )
    };
    assert!(make(&vr).is_null());
    let ok = make(&[]);
    assert!(!ok.is_null());
    rotor_airloads::fmi3::exports::fmi3FreeInstance(ok);
}
