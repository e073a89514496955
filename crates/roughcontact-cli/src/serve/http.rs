//! The HTTP vocabulary of the server: the body limits, the JSON error responses (their
//! kinds, bodies and statuses) and JSON answers. The bottom of `serve`: the page, the
//! OpenAPI document and the routes use it.

use std::time::Duration;

use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use roughcontact::case::BODY;
use roughcontact::params::{FrontEnd, Name};
use roughcontact::{ParamError, SolveError};
use schemars::JsonSchema;
use serde::Serialize;

/// Largest request body accepted, bytes (a case is a few hundred).
pub const MAX_BODY: usize = 64 * 1024;

/// Seconds a client has to send a request's body once its headers are in.
pub const BODY_TIMEOUT: Duration = Duration::from_secs(10);

/// What went wrong, as the `kind` of an error response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// A parameter was rejected (HTTP 400).
    Parameter,
    /// The body is not a JSON object of case keys (400), too large (413), not sent in
    /// time (408), or not declared `application/json` (415).
    Body,
    /// A request to a host name the server does not answer to, or from a page of another
    /// origin (403).
    Forbidden,
    /// A method the path does not take (405).
    Method,
    /// The model gave no trustworthy answer: not converged, a load the hardness law cannot
    /// carry, a result outside floating point (422).
    Convergence,
    /// The computation took longer than the server's timeout, or every worker stayed busy
    /// for as long, or too many expensive requests are waiting (503).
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
    /// An error of `kind` with `status` and `message`.
    pub fn new(status: StatusCode, kind: ErrorKind, message: impl Into<String>) -> Self {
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

    /// The same error with the solver's failure code (`work_limit`).
    pub fn with_code(mut self, code: &'static str) -> Self {
        self.body.error.code = Some(code);
        self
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

/// `value` as a JSON response (pretty, as the CLI prints it, its schema version first).
pub fn json_response<T: Serialize>(status: StatusCode, value: &T) -> Response {
    raw_json_response(status, &roughcontact::schema::Versioned::new(value))
}

/// `value` as a JSON response as it is (the OpenAPI document, which carries its own
/// versions).
pub fn raw_json_response<T: Serialize>(status: StatusCode, value: &T) -> Response {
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
