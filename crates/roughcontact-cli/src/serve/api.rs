//! The JSON API: routes, the request case, errors as JSON, the bounded compute pool.

use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::body::Body;
use axum::extract::Request;
use axum::http::{header, Method, StatusCode};
use axum::middleware::Next;
use axum::response::{Html, IntoResponse, Response};
use axum::routing::{get, post, MethodRouter};
use axum::Router;
use roughcontact::budget::{self, Cancel, Meter, Stop};
use roughcontact::case::CaseSpec;
use roughcontact::params::{Command, Key, Name, Param};
use roughcontact::{ParamError, SolveError, Solver};
use serde::Serialize;
use tokio::sync::Semaphore;

use super::http::{json_response, raw_json_response, ApiError, ErrorKind, BODY_TIMEOUT, MAX_BODY};
use super::{openapi, page};

/// Work a request may spend on the light lane before it is moved to the heavy one
/// (multiply-adds: 1e7, about ten milliseconds; a Table 1 solve spends 1.3e5, the page's
/// view of it, with the resistance chart's nine loads, 1.8e6).
pub const LIGHT_WORK: u64 = 10_000_000;

/// Heavy requests that may wait for the heavy lane; beyond them a heavy request is
/// answered 503 at once (a flood of expensive requests is refused, not queued).
pub const HEAVY_QUEUE: usize = 8;

/// Which pool a request computes on. The light lane has as many workers as cores; the
/// heavy lane half as many (at least one), so that expensive requests never take every
/// core from the calculator's ordinary ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lane {
    /// Ordinary requests (graded grids at the default accuracy).
    Light,
    /// Fixed grids of more than 400 rings, accuracy targets below 1e-6, a work limit
    /// above [`LIGHT_WORK`], and light requests that spent [`LIGHT_WORK`].
    Heavy,
}

/// What every request shares: the lanes' permits, the solver (its influence matrices
/// are built once for all requests), the limits and the names the server answers to.
#[derive(Debug)]
pub struct State {
    light: Arc<Semaphore>,
    heavy: Arc<Semaphore>,
    heavy_waiting: AtomicUsize,
    timeout: Duration,
    solver: Solver,
    /// Most uniform rings a request may ask for.
    pub max_grid_points: u64,
    /// Most work one request may spend (multiply-adds, all its solves together).
    pub max_work: u64,
    /// Host names (without the port) requests may be addressed to.
    hosts: Vec<String>,
    /// Whether any IP address literal is taken as the `Host` (serving other machines).
    any_address: bool,
}

impl State {
    /// `workers` solves at once on the light lane (half as many on the heavy one), each
    /// request answered within `timeout`, spending at most `max_work`; requests must name
    /// one of `hosts` in their `Host` header (and their `Origin`, if they send one), or a
    /// loopback address (any address with `any_address`).
    pub fn new(
        workers: usize,
        timeout: Duration,
        max_grid_points: u64,
        max_work: u64,
        hosts: Vec<String>,
        any_address: bool,
    ) -> Self {
        Self {
            light: Arc::new(Semaphore::new(workers.max(1))),
            heavy: Arc::new(Semaphore::new((workers / 2).max(1))),
            heavy_waiting: AtomicUsize::new(0),
            timeout,
            solver: Solver::default(),
            max_grid_points,
            max_work,
            hosts,
            any_address,
        }
    }
}

/// The routes, behind the checks every request passes first ([`guard`]).
pub fn router(state: Arc<State>) -> Router {
    let mut router = Router::new()
        .route("/", get(|| async { Html(page::html()) }))
        .route("/api/openapi.json", get(openapi_document))
        .route("/api/view", post(view));
    // the registry's served commands, each at its path
    for (path, entry) in roughcontact::registry::web() {
        if let Some(handler) = entry.case.and_then(handler) {
            router = router.route(path, handler);
        }
    }
    router
        .fallback(|| async {
            ApiError::new(
                StatusCode::NOT_FOUND,
                ErrorKind::NotFound,
                "no such page or endpoint",
            )
        })
        .method_not_allowed_fallback(|method: Method| async move {
            ApiError::new(
                StatusCode::METHOD_NOT_ALLOWED,
                ErrorKind::Method,
                format!("{method} is not answered here: the API takes POST, the page GET"),
            )
        })
        .layer(axum::middleware::from_fn_with_state(state.clone(), guard))
        .with_state(state)
}

/// The host part of a `Host` header or an origin's authority (`localhost:8787` ->
/// `localhost`, `[::1]:8787` -> `::1`).
fn host_name(authority: &str) -> &str {
    if let Some(rest) = authority.strip_prefix('[') {
        return rest.split(']').next().unwrap_or(rest);
    }
    authority.rsplit_once(':').map_or(authority, |(h, port)| {
        if port.bytes().all(|b| b.is_ascii_digit()) {
            h
        } else {
            authority
        }
    })
}

/// The checks before any route: the `Host` must be one of the server's names (a page
/// on another site that resolves its own name to 127.0.0.1, DNS rebinding, gets 403);
/// a POST that carries an `Origin` must come from one of them (a cross-site form or
/// fetch gets 403).
async fn guard(
    axum::extract::State(state): axum::extract::State<Arc<State>>,
    request: Request,
    next: Next,
) -> Response {
    let headers = request.headers();
    let host = headers
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .map(host_name);
    // a name of the server's, or an address literal: DNS rebinding needs a name that the
    // attacker's DNS answers, and loopback addresses are the server's own; any address
    // only when other machines are served (--allow-remote)
    let known = |name: &str| {
        state.hosts.iter().any(|h| h.eq_ignore_ascii_case(name))
            || name
                .parse::<std::net::IpAddr>()
                .is_ok_and(|ip| ip.is_loopback() || state.any_address)
    };
    match host {
        Some(h) if known(h) => {}
        Some(h) => {
            return ApiError::new(
                StatusCode::FORBIDDEN,
                ErrorKind::Forbidden,
                format!(
                    "this server answers requests to {} only, not to {h:?} (serve --allow-host \
                     adds a name)",
                    state.hosts.join(", ")
                ),
            )
            .into_response()
        }
        None => {
            return ApiError::new(
                StatusCode::BAD_REQUEST,
                ErrorKind::Forbidden,
                "the request has no Host header",
            )
            .into_response()
        }
    }
    if request.method() == Method::POST {
        if let Some(origin) = headers.get(header::ORIGIN) {
            let authority = origin
                .to_str()
                .ok()
                .and_then(|o| {
                    o.strip_prefix("http://")
                        .or_else(|| o.strip_prefix("https://"))
                })
                .map(|a| a.split('/').next().unwrap_or(a));
            if !authority.is_some_and(|a| known(host_name(a))) {
                return ApiError::new(
                    StatusCode::FORBIDDEN,
                    ErrorKind::Forbidden,
                    "a request from a page of another origin is not answered",
                )
                .into_response();
            }
        }
    }
    next.run(request).await
}

async fn openapi_document() -> Response {
    raw_json_response(StatusCode::OK, &openapi::document())
}

/// The body of a request: declared `application/json` (415 otherwise: a page of another
/// site can make a browser send text/plain or a form without asking first), at most
/// [`MAX_BODY`] bytes (413), sent within [`BODY_TIMEOUT`] (408), UTF-8.
pub async fn body_of(request: Request) -> Result<String, ApiError> {
    let json = request
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .is_some_and(|v| v.trim().eq_ignore_ascii_case("application/json"));
    if !json {
        return Err(ApiError::new(
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
            ErrorKind::Body,
            "the request body must be declared Content-Type: application/json",
        ));
    }
    let body: Body = request.into_body();
    let bytes = match tokio::time::timeout(BODY_TIMEOUT, axum::body::to_bytes(body, MAX_BODY)).await
    {
        Err(_) => {
            return Err(ApiError::new(
                StatusCode::REQUEST_TIMEOUT,
                ErrorKind::Body,
                format!(
                    "the request body did not arrive within {} s",
                    BODY_TIMEOUT.as_secs()
                ),
            ))
        }
        Ok(Err(_)) => {
            return Err(ApiError::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                ErrorKind::Body,
                format!("the request body is larger than {MAX_BODY} bytes (or was cut off)"),
            ))
        }
        Ok(Ok(b)) => b,
    };
    String::from_utf8(bytes.to_vec()).map_err(|_| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorKind::Body,
            "the request body is not UTF-8",
        )
    })
}

/// The case of a request body: a JSON object with the TOML keys (as a case file: keys the
/// endpoint does not use are ignored), within the server's compute limits.
pub fn case_of(text: &str, state: &State) -> Result<CaseSpec, ApiError> {
    let mut case = CaseSpec::from_json(text, "request body").map_err(|e| ApiError::param(&e))?;
    if let Some(w) = case
        .number(Param::WorkLimit)
        .filter(|&w| w > state.max_work as f64)
    {
        return Err(ApiError::param(&ParamError::invalid(
            Key::effective(Param::WorkLimit),
            w,
            format!(
                "must be at most {:e} on this server (serve --max-work)",
                state.max_work as f64
            ),
        )));
    }
    if let Some((key, _)) = case
        .entries()
        .find(|(k, _)| k.param.info().kind == roughcontact::params::Kind::File)
    {
        return Err(ApiError::param(&ParamError::Unreadable {
            param: Name::Key(*key),
            text: case.text(*key).unwrap_or_default().to_string(),
            why: "this server reads no files: give the roughness and slope (measure the \
                  surface with `roughcontact surface`)"
                .into(),
        }));
    }
    case.apply_materials().map_err(|e| ApiError::param(&e))?;
    let grid = Key::effective(Param::GridPoints);
    if let Some(n) = case
        .count(Param::GridPoints)
        .filter(|&n| n > state.max_grid_points)
    {
        return Err(ApiError::param(&ParamError::invalid(
            grid,
            n as f64,
            format!(
                "must be at most {} on this server (serve --max-grid-points)",
                state.max_grid_points
            ),
        )));
    }
    Ok(case)
}

/// The lane a case computes on ([`Lane`]).
pub fn lane_of(case: &CaseSpec) -> Lane {
    let heavy = case.count(Param::GridPoints).is_some_and(|n| n > 400)
        || case.number(Param::Accuracy).is_some_and(|a| a < 1e-6)
        || case
            .number(Param::WorkLimit)
            .is_some_and(|w| w > LIGHT_WORK as f64);
    if heavy {
        Lane::Heavy
    } else {
        Lane::Light
    }
}

/// What a request's work gets: the server's solver with the request's cancellation token.
pub type Work<T> = Arc<dyn Fn(&Solver) -> Result<T, ApiError> + Send + Sync>;

/// Runs `work` on its lane, within the request's deadline (the timeout from now) and work
/// budget: waits for a worker, computes on it with a cancellation token that the deadline
/// trips, so a request past its timeout frees its worker within one Newton iteration (or
/// boundary-element iteration, or sample) and is answered 503. A light request that
/// spends [`LIGHT_WORK`] is moved to the heavy lane and computed again there with the
/// whole budget; a heavy request finds at most [`HEAVY_QUEUE`] others waiting, or is
/// answered 503 at once.
pub async fn compute<T: Send + 'static>(
    state: &Arc<State>,
    lane: Lane,
    work: Work<T>,
) -> Result<T, ApiError> {
    let deadline = Instant::now() + state.timeout;
    let cancel = Cancel::with_deadline(deadline);
    let mut lane = lane;
    loop {
        let budget = match lane {
            Lane::Light => LIGHT_WORK.min(state.max_work),
            Lane::Heavy => state.max_work,
        };
        let (out, stop) = run_on(state, lane, deadline, &cancel, budget, work.clone()).await?;
        match (stop, lane) {
            (Some(Stop::Exhausted { .. }), Lane::Light) if budget < state.max_work => {
                lane = Lane::Heavy;
            }
            (Some(Stop::Exhausted { limit, .. }), _) => {
                let e = ApiError::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    ErrorKind::Convergence,
                    format!(
                        "the request spent the server's work limit of {:e} multiply-adds \
                         without an answer (serve --max-work)",
                        limit as f64
                    ),
                );
                return Err(e.with_code("work_limit"));
            }
            (Some(Stop::Cancelled), _) => return Err(late(state)),
            (None, _) => return out,
        }
    }
}

fn late(state: &State) -> ApiError {
    ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        ErrorKind::Timeout,
        format!(
            "no answer within the server's timeout of {} s (serve --timeout)",
            state.timeout.as_secs_f64()
        ),
    )
}

/// One attempt on one lane: `(the answer, why the request's meter stopped it, if it did)`.
async fn run_on<T: Send + 'static>(
    state: &Arc<State>,
    lane: Lane,
    deadline: Instant,
    cancel: &Cancel,
    budget: u64,
    work: Work<T>,
) -> Result<(Result<T, ApiError>, Option<Stop>), ApiError> {
    let pool = match lane {
        Lane::Light => state.light.clone(),
        Lane::Heavy => {
            if state.heavy_waiting.fetch_add(1, Ordering::SeqCst) >= HEAVY_QUEUE {
                state.heavy_waiting.fetch_sub(1, Ordering::SeqCst);
                return Err(ApiError::new(
                    StatusCode::SERVICE_UNAVAILABLE,
                    ErrorKind::Timeout,
                    format!(
                        "{HEAVY_QUEUE} expensive requests (large grids, tight accuracy, or much \
                         work) are already waiting: try again later"
                    ),
                ));
            }
            state.heavy.clone()
        }
    };
    let permit = tokio::time::timeout_at(deadline.into(), pool.acquire_owned()).await;
    if lane == Lane::Heavy {
        state.heavy_waiting.fetch_sub(1, Ordering::SeqCst);
    }
    let permit = permit.map_err(|_| late(state))?.map_err(|_| {
        ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            ErrorKind::Timeout,
            "shutting down",
        )
    })?;
    let solver = state.solver.with_cancel(cancel.clone());
    let token = cancel.clone();
    let task = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        let meter = Meter::install(budget, Some(&token));
        let out = std::panic::catch_unwind(AssertUnwindSafe(|| work(&solver)));
        let stop = budget::stopped();
        drop(meter);
        (out, stop)
    });
    // the deadline trips the token: the worker stops within an iteration and returns;
    // the answer is not waited for past the deadline
    match tokio::time::timeout_at(deadline.into(), task).await {
        Err(_) => {
            cancel.cancel();
            Err(late(state))
        }
        Ok(Ok((Ok(result), stop))) => Ok((result, stop)),
        Ok(_) => Err(ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            ErrorKind::Internal,
            "internal error (the server's log has the detail; please report)",
        )),
    }
}

/// One endpoint of a command: the body, the case, then `f` on its lane, then the CLI's
/// JSON.
async fn endpoint<T, F>(state: Arc<State>, request: Request, f: F) -> Response
where
    T: Serialize + Send + 'static,
    F: Fn(&CaseSpec, &Solver) -> Result<T, SolveError> + Send + Sync + 'static,
{
    let result = async {
        let text = body_of(request).await?;
        let case = Arc::new(case_of(&text, &state)?);
        let lane = lane_of(&case);
        let work: Work<T> =
            Arc::new(move |solver| f(&case, solver).map_err(|e| ApiError::solve(&e)));
        compute(&state, lane, work).await
    }
    .await;
    match result {
        Ok(report) => json_response(StatusCode::OK, &report),
        Err(e) => e.into_response(),
    }
}

type Shared = axum::extract::State<Arc<State>>;

/// The handler of a served command (the registry's entries with a web path): the library
/// call the endpoint runs. `None` for a command the API has no handler for, which the
/// tests refuse for every served one.
fn handler(command: Command) -> Option<MethodRouter<Arc<State>>> {
    match command {
        Command::Hertz => Some(post(hertz)),
        Command::Solve => Some(post(solve)),
        Command::Thermal => Some(post(thermal)),
        Command::Persson => Some(post(persson)),
        _ => None,
    }
}

async fn hertz(axum::extract::State(s): Shared, request: Request) -> Response {
    endpoint(s, request, |c, _| roughcontact::report::hertz(c)).await
}

async fn solve(axum::extract::State(s): Shared, request: Request) -> Response {
    endpoint(s, request, roughcontact::report::solve).await
}

async fn thermal(axum::extract::State(s): Shared, request: Request) -> Response {
    endpoint(s, request, roughcontact::report::thermal).await
}

/// Persson's theory at the case's `pressure` (one; the CLI's range is its own grammar) on
/// its self-affine spectrum (the API takes no files: no map, no PSD).
async fn persson(axum::extract::State(s): Shared, request: Request) -> Response {
    endpoint(s, request, |c, _| {
        roughcontact::report::persson(c, None, &[], None)
    })
    .await
}

async fn view(axum::extract::State(s): Shared, request: Request) -> Response {
    let result = async {
        let text = body_of(request).await?;
        let case = Arc::new(case_of(&text, &s)?);
        let lane = lane_of(&case);
        let work: Work<page::View> = Arc::new(move |solver| page::view(&case, solver));
        compute(&s, lane, work).await
    }
    .await;
    match result {
        Ok(v) => json_response(StatusCode::OK, &v),
        Err(e) => e.into_response(),
    }
}

#[cfg(test)]
mod registry_tests {
    use super::*;

    /// Every command the registry serves has its handler.
    #[test]
    fn every_served_command_has_a_handler() {
        for (path, entry) in roughcontact::registry::web() {
            let command = entry.case.expect("a served command takes a case");
            assert!(handler(command).is_some(), "{path}: no handler");
        }
    }
}
