//! The JSON API: routes, the request case, errors as JSON, the bounded compute pool.

use std::panic::AssertUnwindSafe;
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::DefaultBodyLimit;
use axum::http::{header, StatusCode};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::{get, post};
use axum::Router;
use roughcontact::case::{CaseSpec, BODY};
use roughcontact::params::{Command, FrontEnd, Key, Name, Param};
use roughcontact::{ParamError, SolveError};
use schemars::JsonSchema;
use serde::Serialize;
use tokio::sync::Semaphore;

use super::{openapi, page};

/// Largest request body accepted, bytes (a case is a few hundred).
pub const MAX_BODY: usize = 64 * 1024;

/// What every request shares: the pool's permits and the limits.
#[derive(Debug)]
pub struct State {
    pool: Arc<Semaphore>,
    timeout: Duration,
    /// Most uniform rings a request may ask for.
    pub max_grid_points: u64,
}

impl State {
    /// `workers` solves at once, each answered within `timeout`.
    pub fn new(workers: usize, timeout: Duration, max_grid_points: u64) -> Self {
        Self {
            pool: Arc::new(Semaphore::new(workers)),
            timeout,
            max_grid_points,
        }
    }
}

/// The routes.
pub fn router(state: Arc<State>) -> Router {
    Router::new()
        .route("/", get(|| async { Html(page::html()) }))
        .route("/api/openapi.json", get(openapi_document))
        .route("/api/hertz", post(hertz))
        .route("/api/solve", post(solve))
        .route("/api/thermal", post(thermal))
        .route("/api/view", post(view))
        .fallback(|| async {
            ApiError::new(
                StatusCode::NOT_FOUND,
                ErrorKind::NotFound,
                "no such page or endpoint",
            )
        })
        .layer(DefaultBodyLimit::max(MAX_BODY))
        .with_state(state)
}

async fn openapi_document() -> Response {
    json_response(StatusCode::OK, &openapi::document())
}

/// What went wrong, as the `kind` of an error response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// A parameter was rejected (HTTP 400).
    Parameter,
    /// The body is not a JSON object of case keys, or too large (400, 413).
    Body,
    /// The model gave no trustworthy answer: not converged, a load the hardness law cannot
    /// carry, a result outside floating point (422).
    Convergence,
    /// The computation took longer than the server's timeout, or every worker stayed busy
    /// for as long (503).
    Timeout,
    /// No such endpoint (404).
    NotFound,
    /// A bug: the server's log has the detail (500, without a backtrace).
    Internal,
}

/// The body of every error response.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ErrorBody {
    /// The error.
    pub error: ErrorDetail,
}

/// One error.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ErrorDetail {
    /// The kind of error.
    pub kind: ErrorKind,
    /// The parameter the error is about, by its TOML key (`load`, `body1.modulus`); null
    /// when it is about none.
    pub parameter: Option<String>,
    /// Every parameter the error names (a conflict names several).
    pub parameters: Vec<String>,
    /// What is wrong and what to do, with parameters by their TOML keys.
    pub message: String,
    /// The solver's failure code (`not_converged`, `hardness_law_exceeded`, `non_finite`),
    /// for kind `convergence`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub code: Option<&'static str>,
}

/// An error response.
#[derive(Debug, Clone)]
pub struct ApiError {
    status: StatusCode,
    body: ErrorBody,
}

impl ApiError {
    fn new(status: StatusCode, kind: ErrorKind, message: impl Into<String>) -> Self {
        Self {
            status,
            body: ErrorBody {
                error: ErrorDetail {
                    kind,
                    parameter: None,
                    parameters: Vec::new(),
                    message: message.into(),
                    code: None,
                },
            },
        }
    }

    /// A rejected parameter: 400 naming it.
    pub fn param(e: &ParamError) -> Self {
        let names: Vec<String> = match e {
            ParamError::Conflict { params, .. } => params.iter().map(Name::name).collect(),
            ParamError::Unknown { name, .. } => vec![name.clone()],
            other => other.param().iter().map(Name::name).collect(),
        };
        if let ParamError::Unreadable {
            param: Name::Other(BODY),
            why,
            ..
        } = e
        {
            return Self::new(
                StatusCode::BAD_REQUEST,
                ErrorKind::Body,
                format!("the request body is {why}"),
            );
        }
        let mut err = Self::new(
            StatusCode::BAD_REQUEST,
            ErrorKind::Parameter,
            e.render(FrontEnd::Toml),
        );
        err.body.error.parameter = names.first().cloned();
        err.body.error.parameters = names;
        err
    }

    /// A solver failure: 400 for a parameter, 422 otherwise.
    pub fn solve(e: &SolveError) -> Self {
        match e {
            SolveError::Param(p) => Self::param(p),
            other => {
                let mut err = Self::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    ErrorKind::Convergence,
                    other.render(FrontEnd::Toml),
                );
                err.body.error.code = Some(other.code());
                err
            }
        }
    }

    /// An internal error (a bug): 500 without detail beyond `what`.
    pub fn internal(what: &str) -> Self {
        crate::output::stderr_line(&format!("internal error (please report): {what}"));
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            ErrorKind::Internal,
            "internal error (the server's log has the detail; please report)",
        )
    }

    /// The error's body.
    pub fn body(&self) -> &ErrorBody {
        &self.body
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        json_response(self.status, &self.body)
    }
}

/// `value` as a JSON response (pretty, as the CLI prints it).
pub fn json_response<T: Serialize>(status: StatusCode, value: &T) -> Response {
    match serde_json::to_string_pretty(value) {
        Ok(mut text) => {
            text.push('\n');
            (status, [(header::CONTENT_TYPE, "application/json")], text).into_response()
        }
        Err(e) => {
            let body = format!(
                "{{\"error\":{{\"kind\":\"internal\",\"parameter\":null,\"parameters\":[],\
                 \"message\":{:?}}}}}",
                e.to_string()
            );
            (
                StatusCode::INTERNAL_SERVER_ERROR,
                [(header::CONTENT_TYPE, "application/json")],
                body,
            )
                .into_response()
        }
    }
}

/// The case of a request body: a JSON object with the TOML keys (as a case file: keys the
/// endpoint does not use are ignored), within the server's compute limits.
pub fn case_of(body: Result<Bytes, BytesRejection>, state: &State) -> Result<CaseSpec, ApiError> {
    let bytes = body.map_err(|rejection| {
        let status = rejection.status();
        let message = if status == StatusCode::PAYLOAD_TOO_LARGE {
            format!("the request body is larger than {MAX_BODY} bytes")
        } else {
            rejection.body_text()
        };
        ApiError::new(status, ErrorKind::Body, message)
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|_| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorKind::Body,
            "the request body is not UTF-8",
        )
    })?;
    let mut case = CaseSpec::from_json(text, "request body").map_err(|e| ApiError::param(&e))?;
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

/// Runs `work` on the bounded pool: waits for a worker, then computes, both within the
/// timeout. A computation past its timeout finishes on its worker (the numerics cannot be
/// interrupted), keeping the worker, so the pool stays bounded; its answer is dropped.
pub async fn compute<T, F>(state: &State, work: F) -> Result<T, ApiError>
where
    T: Send + 'static,
    F: FnOnce() -> Result<T, ApiError> + Send + 'static,
{
    let deadline = Instant::now() + state.timeout;
    let late = || {
        ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            ErrorKind::Timeout,
            format!(
                "no answer within the server's timeout of {} s (serve --timeout)",
                state.timeout.as_secs_f64()
            ),
        )
    };
    let permit = tokio::time::timeout_at(deadline.into(), state.pool.clone().acquire_owned())
        .await
        .map_err(|_| late())?
        .map_err(|_| {
            ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                ErrorKind::Timeout,
                "shutting down",
            )
        })?;
    let task = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        std::panic::catch_unwind(AssertUnwindSafe(work))
    });
    match tokio::time::timeout_at(deadline.into(), task).await {
        Err(_) => Err(late()),
        Ok(Ok(Ok(result))) => result,
        Ok(_) => Err(ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            ErrorKind::Internal,
            "internal error (the server's log has the detail; please report)",
        )),
    }
}

/// One endpoint of a command: the case, then `f` on the pool, then the CLI's JSON.
async fn endpoint<T, F>(state: Arc<State>, body: Result<Bytes, BytesRejection>, f: F) -> Response
where
    T: Serialize + Send + 'static,
    F: FnOnce(&CaseSpec) -> Result<T, SolveError> + Send + 'static,
{
    let result = match case_of(body, &state) {
        Ok(case) => compute(&state, move || f(&case).map_err(|e| ApiError::solve(&e))).await,
        Err(e) => Err(e),
    };
    match result {
        Ok(report) => json_response(StatusCode::OK, &report),
        Err(e) => e.into_response(),
    }
}

type Shared = axum::extract::State<Arc<State>>;

async fn hertz(axum::extract::State(s): Shared, body: Result<Bytes, BytesRejection>) -> Response {
    endpoint(s, body, roughcontact::report::hertz).await
}

async fn solve(axum::extract::State(s): Shared, body: Result<Bytes, BytesRejection>) -> Response {
    endpoint(s, body, |c| {
        roughcontact::report::solve(c, &roughcontact::Solver::default())
    })
    .await
}

async fn thermal(axum::extract::State(s): Shared, body: Result<Bytes, BytesRejection>) -> Response {
    endpoint(s, body, |c| {
        roughcontact::report::thermal(c, &roughcontact::Solver::default())
    })
    .await
}

async fn view(axum::extract::State(s): Shared, body: Result<Bytes, BytesRejection>) -> Response {
    let result = match case_of(body, &s) {
        Ok(case) => compute(&s, move || page::view(&case)).await,
        Err(e) => Err(e),
    };
    match result {
        Ok(v) => json_response(StatusCode::OK, &v),
        Err(e) => e.into_response(),
    }
}

/// The commands the API answers, with their paths (for the OpenAPI document).
pub const ENDPOINTS: [(&str, Command); 3] = [
    ("/api/hertz", Command::Hertz),
    ("/api/solve", Command::Solve),
    ("/api/thermal", Command::Thermal),
];
