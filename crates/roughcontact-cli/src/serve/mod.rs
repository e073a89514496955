//! `roughcontact serve`: a local web calculator on the same engine, and its JSON API.
//!
//! * `GET /`: one page, its form generated from the parameter table ([`page`]);
//! * `POST /api/hertz`, `/api/solve`, `/api/thermal`: the case as a JSON object with the
//!   TOML keys, answered with exactly the CLI's `--format json` object ([`api`]);
//! * `POST /api/view`: what the page shows (the CLI's summary, the figures as SVG, the
//!   downloads);
//! * `GET /api/openapi.json`: the OpenAPI document, generated from the same types
//!   ([`openapi`]).
//!
//! Safety: loopback unless `--allow-remote`; requests addressed to the server's own names
//! only (`Host`, and `Origin` on a POST: no DNS rebinding, no cross-site requests) and
//! declared `application/json`; headers within [`HEADER_TIMEOUT`] (also the idle time of a
//! kept-alive connection), bodies of at most [`api::MAX_BODY`] bytes within
//! [`api::BODY_TIMEOUT`], at most [`MAX_CONNECTIONS`] connections; compute limits per
//! request (grid rings, work); solves on two lanes (ordinary and expensive requests,
//! [`api::Lane`]) with a timeout that cancels the computation and frees its worker; no
//! request touches the file system.

pub mod api;
pub mod http;
pub mod openapi;
pub mod page;

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::sync::Arc;
use std::time::Duration;

use clap::Args;

use crate::error::CliError;
use crate::output;

/// The default port of `serve`.
pub const DEFAULT_PORT: u16 = 8787;

/// Most solves a server computes at once (each is a blocking thread).
pub const MAX_WORKERS: usize = 1024;

/// Seconds a client has to send a request's headers, and the longest a kept-alive
/// connection may stay idle.
pub const HEADER_TIMEOUT: Duration = Duration::from_secs(5);

/// The header (and idle) timeout of a connection accepted while more than half of
/// [`MAX_CONNECTIONS`] are open: under a flood of slow or idle connections each new one
/// lives a second unless it sends its request.
pub const BUSY_HEADER_TIMEOUT: Duration = Duration::from_secs(1);

/// Connections held at once; more are closed as they are accepted. (The server raises its
/// open-file limit to hold them, where the hard limit allows.)
pub const MAX_CONNECTIONS: usize = 1024;

/// Arguments of `roughcontact serve`.
#[derive(Debug, Args)]
pub struct ServeArgs {
    /// Address to listen on. Anything but a loopback address needs --allow-remote.
    #[arg(long, default_value_t = IpAddr::V4(Ipv4Addr::LOCALHOST))]
    bind: IpAddr,
    /// Port to listen on (0: any free port; the URL printed says which).
    #[arg(long, default_value_t = DEFAULT_PORT)]
    port: u16,
    /// Allow binding to a non-loopback address: anyone who can reach it can make the
    /// server compute (there is no authentication).
    #[arg(long)]
    allow_remote: bool,
    /// Seconds a request may compute before it is answered with 503.
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS")]
    timeout: f64,
    /// Most uniform rings a request may ask for (grid_points).
    #[arg(long, default_value_t = 1600, value_name = "N")]
    max_grid_points: u64,
    /// Solves computed at once (default: the number of cores).
    #[arg(long, value_name = "N")]
    workers: Option<usize>,
    /// Most work one request may spend, multiply-adds (all its solves together; a Table 1
    /// solve spends 1.3e5, the page's view of Table 1 on 1600 uniform rings 1.6e10).
    #[arg(long, default_value_t = 5e10, value_name = "N")]
    max_work: f64,
    /// Another host name requests may be addressed to (the Host header), besides
    /// localhost and the loopback addresses (with --allow-remote, any address). Repeat
    /// for more.
    #[arg(long, value_name = "NAME")]
    allow_host: Vec<String>,
}

/// Runs the command: serves until interrupted (Ctrl-C).
pub fn run(args: &ServeArgs) -> Result<(), CliError> {
    if !(args.timeout.is_finite() && (0.01..=3600.0).contains(&args.timeout)) {
        return Err(CliError::Input(format!(
            "--timeout {}: must be from 0.01 to 3600 seconds",
            args.timeout
        )));
    }
    if !(16..=roughcontact::limits::max_grid_points()).contains(&args.max_grid_points) {
        return Err(CliError::Input(format!(
            "--max-grid-points {}: must be from 16 to {} (the library's limit)",
            args.max_grid_points,
            roughcontact::limits::max_grid_points()
        )));
    }
    if let Some(n) = args.workers.filter(|n| !(1..=MAX_WORKERS).contains(n)) {
        return Err(CliError::Input(format!(
            "--workers {n}: must be from 1 to {MAX_WORKERS}"
        )));
    }
    if !args.bind.is_loopback() && !args.allow_remote {
        return Err(CliError::Input(format!(
            "--bind {}: not a loopback address; pass --allow-remote to serve other machines \
             (there is no authentication)",
            args.bind
        )));
    }
    if !(args.max_work.is_finite() && (1e6..=1e15).contains(&args.max_work)) {
        return Err(CliError::Input(format!(
            "--max-work {}: must be from 1e6 to 1e15 multiply-adds",
            args.max_work
        )));
    }
    let workers = args.workers.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let mut hosts: Vec<String> = ["localhost", "127.0.0.1", "::1"].map(String::from).to_vec();
    hosts.push(args.bind.to_string());
    hosts.extend(args.allow_host.iter().map(|h| h.trim().to_string()));
    let state = Arc::new(api::State::new(
        workers,
        Duration::from_secs_f64(args.timeout),
        args.max_grid_points,
        args.max_work as u64,
        hosts,
        args.allow_remote,
    ));
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .max_blocking_threads(workers.max(1) + workers.div_ceil(2) + 2)
        .enable_all()
        .build()
        .map_err(|e| CliError::Other(format!("cannot start the server: {e}")))?;
    runtime.block_on(async move {
        let addr = SocketAddr::new(args.bind, args.port);
        let listener = tokio::net::TcpListener::bind(addr)
            .await
            .map_err(|e| CliError::Other(format!("cannot listen on {addr}: {e}")))?;
        let local = listener
            .local_addr()
            .map_err(|e| CliError::Other(format!("cannot listen on {addr}: {e}")))?;
        if !args.bind.is_loopback() {
            output::stderr_line(&format!(
                "warning: serving on {local}, reachable from other machines, without \
                 authentication"
            ));
        }
        output::write_stdout(&format!("roughcontact serving on http://{local}/\n"))?;
        serve(listener, api::router(state)).await;
        Ok(())
    })
}

/// Accepts connections until Ctrl-C: each served by hyper with the header timeout (also
/// the keep-alive idle timeout; [`BUSY_HEADER_TIMEOUT`] when more than half the
/// connections are taken), at most [`MAX_CONNECTIONS`] at once (the rest are closed as
/// they are accepted: a flood of idle connections cannot hold the server's memory).
async fn serve(listener: tokio::net::TcpListener, router: axum::Router) {
    use hyper_util::rt::{TokioIo, TokioTimer};
    use tower::ServiceExt as _;
    // descriptors for every connection, the listener and the files of the process
    let _ = rlimit::increase_nofile_limit(MAX_CONNECTIONS as u64 + 64);
    let connections = Arc::new(tokio::sync::Semaphore::new(MAX_CONNECTIONS));
    let shutdown = tokio::signal::ctrl_c();
    tokio::pin!(shutdown);
    loop {
        let accepted = tokio::select! {
            a = listener.accept() => a,
            _ = &mut shutdown => return,
        };
        let Ok((stream, _)) = accepted else {
            // out of descriptors, or a connection reset before it was accepted
            tokio::time::sleep(Duration::from_millis(10)).await;
            continue;
        };
        let Ok(permit) = connections.clone().try_acquire_owned() else {
            drop(stream);
            continue;
        };
        let busy = connections.available_permits() < MAX_CONNECTIONS / 2;
        let header_timeout = if busy {
            BUSY_HEADER_TIMEOUT
        } else {
            HEADER_TIMEOUT
        };
        let service = router
            .clone()
            .map_request(|r: hyper::Request<hyper::body::Incoming>| r.map(axum::body::Body::new));
        tokio::spawn(async move {
            let _permit = permit;
            let _ = hyper::server::conn::http1::Builder::new()
                .timer(TokioTimer::new())
                .header_read_timeout(header_timeout)
                .serve_connection(
                    TokioIo::new(stream),
                    hyper_util::service::TowerToHyperService::new(service),
                )
                .await;
        });
    }
}
