//! The `gripmap` binary: serves the HTTP API (the default) or lists the presets.

use std::net::SocketAddr;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use gripmap::api::server::{ServerConfig, serve as serve_on};
use gripmap::api::{Config, PoolConfig, default_allowed_hosts};
use std::time::Duration;

/// Maps of Achievable Performance of race cars.
#[derive(Debug, Parser)]
#[command(name = "gripmap", version, about)]
struct Cli {
    /// What to do; `serve` when omitted.
    #[command(subcommand)]
    command: Option<Command>,
    /// Address to serve on.
    #[arg(
        long,
        env = "GRIPMAP_ADDR",
        default_value = "127.0.0.1:8080",
        global = true
    )]
    addr: SocketAddr,
    /// Largest request body accepted, bytes.
    #[arg(long, env = "GRIPMAP_MAX_BODY_BYTES", default_value_t = Config::default().max_body_bytes, global = true)]
    max_body_bytes: usize,
    /// Largest number of solves one MAP request may ask for.
    #[arg(long, env = "GRIPMAP_MAX_SOLVES", default_value_t = Config::default().max_solves, global = true)]
    max_solves: u64,
    /// Largest telemetry upload (`/v1/kinematics`), bytes.
    #[arg(long, env = "GRIPMAP_MAX_UPLOAD_BYTES", default_value_t = Config::default().max_upload_bytes, global = true)]
    max_upload_bytes: usize,
    /// Compute threads (and jobs running at once); default: one per core.
    #[arg(long, env = "GRIPMAP_THREADS", global = true, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Jobs that may wait for a compute slot before requests get 503.
    #[arg(long, env = "GRIPMAP_QUEUE", default_value_t = PoolConfig::default().queue, global = true)]
    queue: usize,
    /// Compute deadline per request, ms.
    #[arg(
        long,
        env = "GRIPMAP_DEADLINE_MS",
        default_value_t = 30_000,
        global = true,
        value_parser = clap::value_parser!(u64).range(1..)
    )]
    deadline_ms: u64,
    /// An origin allowed by CORS and to POST from its pages (repeat for several), like
    /// `https://pit.example`; `*` allows any origin (without credentials). None by
    /// default.
    #[arg(
        long = "cors-origin",
        env = "GRIPMAP_CORS_ORIGINS",
        value_delimiter = ',',
        global = true
    )]
    cors_origins: Vec<String>,
    /// The set-up library's SQLite file (created on first start); default
    /// `library.sqlite3` in gripmap's folder of the user's data directory.
    #[arg(
        long,
        env = "GRIPMAP_DB",
        global = true,
        conflicts_with = "database_url"
    )]
    db: Option<std::path::PathBuf>,
    /// The set-up library on PostgreSQL instead: `postgres://user:password@host/db`.
    #[arg(
        long,
        env = "GRIPMAP_DATABASE_URL",
        global = true,
        hide_env_values = true
    )]
    database_url: Option<String>,
    #[command(flatten)]
    service: ServiceArgs,
}

/// Limits and timeouts of the service (`serve` only).
#[derive(Debug, clap::Args)]
struct ServiceArgs {
    /// Largest number of values (rows × channels) one `/v1/kinematics` answer may have.
    #[arg(long, env = "GRIPMAP_MAX_OUTPUT_VALUES", default_value_t = Config::default().max_output_values, global = true)]
    max_output_values: u64,
    /// Streams open at once (`/v1/map/stream`, `/v1/compare/stream`); more get 503.
    #[arg(long, env = "GRIPMAP_MAX_STREAMS", default_value_t = 32, global = true,
          value_parser = clap::value_parser!(u32).range(1..))]
    max_streams: u32,
    /// A `Host` accepted (`name` for any port, or `name:port`; repeat for several).
    /// Default: on a loopback address `localhost`, `127.0.0.1` and `[::1]` with the
    /// bound port; on any other address every host.
    #[arg(
        long = "allowed-host",
        env = "GRIPMAP_ALLOWED_HOSTS",
        value_delimiter = ',',
        global = true,
        value_parser = host_entry
    )]
    allowed_hosts: Vec<String>,
    /// Time a client has to finish a request head once it started it, ms.
    #[arg(long, env = "GRIPMAP_HEADER_TIMEOUT_MS", default_value_t = 10_000, global = true,
          value_parser = clap::value_parser!(u64).range(1..))]
    header_timeout_ms: u64,
    /// Time a connection may wait for its next request sending nothing, ms.
    #[arg(long, env = "GRIPMAP_IDLE_TIMEOUT_MS", default_value_t = 60_000, global = true,
          value_parser = clap::value_parser!(u64).range(1..))]
    idle_timeout_ms: u64,
    /// Time a write may make no progress (the client stopped reading), ms.
    #[arg(long, env = "GRIPMAP_WRITE_TIMEOUT_MS", default_value_t = 30_000, global = true,
          value_parser = clap::value_parser!(u64).range(1..))]
    write_timeout_ms: u64,
    /// Time open requests may run on after SIGTERM or Ctrl-C, ms; then the process
    /// exits with connections still open.
    #[arg(
        long,
        env = "GRIPMAP_SHUTDOWN_GRACE_MS",
        default_value_t = 30_000,
        global = true
    )]
    shutdown_grace_ms: u64,
    /// Log format on standard error: `text` or `json` (one object a line).
    #[arg(long, env = "GRIPMAP_LOG_FORMAT", value_enum, default_value_t = LogFormat::Text, global = true)]
    log_format: LogFormat,
    /// Memory for `/v1/map` and `/v1/compare` answers that name saved versions, MiB
    /// (answered again from memory while their versions exist); 0 disables the cache.
    #[arg(long, env = "GRIPMAP_MAP_CACHE_MIB", default_value_t = Config::default().map_cache_bytes >> 20,
          global = true, value_parser = clap::value_parser!(u64).range(0..=1 << 20))]
    map_cache_mib: u64,
    /// Compute requests need a library token too (once the library has one).
    #[arg(long, env = "GRIPMAP_REQUIRE_TOKEN_FOR_COMPUTE", global = true)]
    require_token_for_compute: bool,
    /// Count failed authentications against the last `X-Forwarded-For` address, the
    /// one the proxy in front saw (set behind one proxy that sets or appends it).
    #[arg(long, env = "GRIPMAP_TRUST_PROXY", global = true)]
    trust_proxy: bool,
    /// An admin token (at least 32 characters) hashed into the library at start when
    /// it has no admin, for a fresh cluster (from a Secret).
    #[arg(
        long,
        env = "GRIPMAP_BOOTSTRAP_ADMIN_TOKEN",
        global = true,
        hide_env_values = true
    )]
    bootstrap_admin_token: Option<String>,
}

/// An `--allowed-host` entry: what a `Host` header may hold (`name` or `name:port`).
fn host_entry(entry: &str) -> Result<String, String> {
    match entry.parse::<axum::http::uri::Authority>() {
        Ok(a) if a.as_str() == entry && !entry.contains('@') => Ok(entry.to_owned()),
        _ => Err(format!(
            "`{entry}` is not a host name or `name:port` as a Host header holds"
        )),
    }
}

/// How log lines are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum LogFormat {
    /// Human-readable, coloured on a terminal only.
    Text,
    /// One JSON object a line, the fields at the top level.
    Json,
}

impl ServiceArgs {
    fn server(&self) -> ServerConfig {
        ServerConfig {
            header_timeout: Duration::from_millis(self.header_timeout_ms),
            idle_timeout: Duration::from_millis(self.idle_timeout_ms),
            write_timeout: Duration::from_millis(self.write_timeout_ms),
            shutdown_grace: Duration::from_millis(self.shutdown_grace_ms),
        }
    }
}

impl Cli {
    fn config(&self) -> Config {
        let defaults = PoolConfig::default();
        Config {
            max_body_bytes: self.max_body_bytes,
            max_solves: self.max_solves,
            max_upload_bytes: self.max_upload_bytes,
            pool: PoolConfig {
                threads: self.threads.map_or(defaults.threads, usize::from),
                queue: self.queue,
                deadline: Duration::from_millis(self.deadline_ms),
            },
            cors_origins: self.cors_origins.clone(),
            max_output_values: self.service.max_output_values,
            max_streams: self.service.max_streams as usize,
            // Known once bound (the port); see `serve`.
            allowed_hosts: self.service.allowed_hosts.clone(),
            // At most 2^20 MiB (1 TiB), so the product fits.
            map_cache_bytes: self.service.map_cache_mib << 20,
            warm_first_visit: true,
        }
    }
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Serve the HTTP API until Ctrl-C or SIGTERM (the default).
    Serve,
    /// Print the preset ids and descriptions.
    Presets,
    /// Print the OpenAPI document (YAML); `openapi.yaml` at the repository root is it.
    Openapi,
    /// Compute a MAP and write the same JSON as `POST /v1/map`.
    Map(MapArgs),
    /// Compute a yaw moment diagram and write the same JSON as `POST /v1/ymd`.
    Ymd(YmdArgs),
    /// Exact set-up sensitivities of the limit, the same JSON as `POST
    /// /v1/sensitivity` (or a table).
    Sensitivity(SensitivityArgs),
    /// Closed-form set-up analysis, the same JSON as `POST /v1/setup/analyze`.
    Analyze(AnalyzeArgs),
    /// Simulate a manoeuvre from a steady state: the same JSON as `POST /v1/simulate`,
    /// or CSV of the time histories.
    Simulate(SimulateArgs),
    /// Telemetry math channels of a CSV log, written as CSV (as `POST /v1/kinematics`
    /// with `Accept: text/csv`).
    Kinematics(KinematicsArgs),
    /// Tyre files.
    #[command(subcommand)]
    Tire(TireCommand),
    /// The set-up library's database (`--db` or `--database-url`).
    #[command(subcommand)]
    Db(gripmap::library::commands::DbCommand),
    /// The set-up library's access tokens (`--db` or `--database-url`).
    #[command(subcommand)]
    Token(gripmap::library::commands::TokenCommand),
}

#[derive(Debug, Subcommand)]
enum TireCommand {
    /// The curves of a `.tir` file: the same JSON as `POST /v1/tires/curves` with the
    /// file's text under `tire.tir`, or CSV.
    Curves(CurvesArgs),
}

/// Options of `gripmap tire curves`.
#[derive(Debug, clap::Args)]
struct CurvesArgs {
    /// The `.tir` file (Magic Formula 6.1 / 6.2).
    file: std::path::PathBuf,
    /// Loads of the curves, N, comma-separated; default 0.5, 1 and 1.5 × FNOMIN.
    #[arg(long, value_delimiter = ',')]
    fz: Option<Vec<f64>>,
    /// Inflation pressure, Pa; default the file's INFLPRES.
    #[arg(long)]
    pressure: Option<f64>,
    /// `json` (as the service answers) or `csv` (rows `curve,fz,x,y`).
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    /// Where to write; standard output when omitted.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// Output format of `gripmap tire curves` and `gripmap simulate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Format {
    /// The JSON of `POST /v1/tires/curves`.
    Json,
    /// One row per point: `curve,fz,x,y` (tire curves); one per output sample (simulate).
    Csv,
}

/// Options of `gripmap analyze`.
#[derive(Debug, clap::Args)]
struct AnalyzeArgs {
    /// A preset id.
    #[arg(long, conflicts_with = "setup", required_unless_present = "setup")]
    preset: Option<String>,
    /// A set-up JSON file.
    #[arg(long)]
    setup: Option<std::path::PathBuf>,
    /// Speeds, m/s, comma-separated.
    #[arg(long, value_delimiter = ',')]
    speeds: Vec<f64>,
    /// Speeds, km/h, comma-separated.
    #[arg(long, value_delimiter = ',')]
    speeds_kmh: Vec<f64>,
    /// Lateral acceleration, m/s².
    #[arg(long, allow_negative_numbers = true, conflicts_with = "lateral_force")]
    lateral_acceleration: Option<f64>,
    /// Lateral force at G, N.
    #[arg(long, allow_negative_numbers = true)]
    lateral_force: Option<f64>,
}

/// Options of `gripmap simulate`.
#[derive(Debug, clap::Args)]
struct SimulateArgs {
    /// A preset id.
    #[arg(long, conflicts_with = "setup", required_unless_present = "setup")]
    preset: Option<String>,
    /// A set-up JSON file.
    #[arg(long)]
    setup: Option<std::path::PathBuf>,
    /// Initial forward speed, m/s.
    #[arg(long)]
    u: f64,
    /// Initial road-wheel steer, deg (default 0: straight running).
    #[arg(long, allow_negative_numbers = true)]
    delta_deg: Option<f64>,
    /// The manoeuvre as JSON, e.g. '{"type": "ramp_steer", "to_deg": 2, "ramp_s": 20}'.
    #[arg(long)]
    manoeuvre: String,
    /// Simulated time, s.
    #[arg(long, allow_negative_numbers = true)]
    duration_s: f64,
    /// Output step, s.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.01)]
    output_step_s: f64,
    /// Relative tolerance of the integrator (default 1e-6).
    #[arg(long)]
    rtol: Option<f64>,
    /// Pseudo longitudinal acceleration, m/s².
    #[arg(long, allow_negative_numbers = true)]
    longitudinal_acceleration: Option<f64>,
    /// `json` (as the service answers) or `csv` (one row per output sample).
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    /// Where to write; standard output when omitted.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// Options of `gripmap kinematics`.
#[derive(Debug, clap::Args)]
struct KinematicsArgs {
    /// The CSV log (header: t,u,beta_hat_deg,r,ax,ay and optionally delta_deg,r_dot).
    log: std::path::PathBuf,
    /// Where to write the channels (CSV); standard output when omitted.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
    /// Mass, kg, for x_N.
    #[arg(long)]
    mass: Option<f64>,
    /// Yaw inertia, kg m², for x_N.
    #[arg(long)]
    yaw_inertia: Option<f64>,
    /// Window of the ṙ estimate, s.
    #[arg(long, default_value_t = 0.1)]
    r_dot_window_s: f64,
}

/// Options of `gripmap ymd`.
#[derive(Debug, clap::Args)]
struct YmdArgs {
    /// A preset id (formula, gp2, fsae, road).
    #[arg(long, conflicts_with = "setup", required_unless_present = "setup")]
    preset: Option<String>,
    /// A set-up JSON file.
    #[arg(long)]
    setup: Option<std::path::PathBuf>,
    /// Forward speed, m/s.
    #[arg(long)]
    u: f64,
    /// Vehicle slip angle grid, deg: `from:to:step`; default `-8:8:1`.
    #[arg(long, allow_hyphen_values = true)]
    beta_deg: Option<String>,
    /// Road-wheel steer grid, deg: `from:to:step`; default `-10:10:1`.
    #[arg(long, allow_hyphen_values = true)]
    steer_deg: Option<String>,
    /// Pseudo longitudinal acceleration, m/s² (+0.5 power-on, −0.5 power-off).
    #[arg(long, allow_negative_numbers = true)]
    longitudinal_acceleration: Option<f64>,
    /// Include per-wheel data.
    #[arg(long)]
    wheels: bool,
    /// Where to write the JSON; standard output when omitted.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// Options of `gripmap sensitivity`.
#[derive(Debug, clap::Args)]
struct SensitivityArgs {
    /// A preset id.
    #[arg(long, conflicts_with = "setup", required_unless_present = "setup")]
    preset: Option<String>,
    /// A set-up JSON file.
    #[arg(long)]
    setup: Option<std::path::PathBuf>,
    /// Speeds, m/s: a list `20,30,40` or a range `20:80:2`.
    #[arg(long)]
    speeds: Option<String>,
    /// Road-wheel steer grid, deg: `from:to:step`.
    #[arg(long)]
    steer_deg: Option<String>,
    /// Pseudo longitudinal acceleration, m/s².
    #[arg(long, allow_negative_numbers = true)]
    longitudinal_acceleration: Option<f64>,
    /// Field paths, comma-separated (default: every numeric field).
    #[arg(long, value_delimiter = ',')]
    fields: Option<Vec<String>>,
    /// Points `u:delta_deg`, comma-separated (`40:1,50:2`).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    points: Option<Vec<String>>,
    /// `json` (as the service answers) or `table` (one row per field: path, value,
    /// unit, then d_limit_ay and elasticity per speed).
    #[arg(long, value_enum, default_value_t = TableFormat::Json)]
    format: TableFormat,
    /// Where to write; standard output when omitted.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// Output format of `gripmap sensitivity`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum TableFormat {
    /// The JSON of `POST /v1/sensitivity`.
    Json,
    /// A text table.
    Table,
}

/// Options of `gripmap map`.
#[derive(Debug, clap::Args)]
struct MapArgs {
    /// A preset id (formula, gp2, fsae, road).
    #[arg(long, conflicts_with = "setup", required_unless_present = "setup")]
    preset: Option<String>,
    /// A set-up JSON file.
    #[arg(long)]
    setup: Option<std::path::PathBuf>,
    /// Speeds, m/s: a list `20,30,40` or a range `20:80:2`.
    #[arg(long)]
    speeds: Option<String>,
    /// Road-wheel steer grid, deg: `from:to:step`.
    #[arg(long)]
    steer_deg: Option<String>,
    /// Constant-steer lines, deg: a list.
    #[arg(long)]
    steer_lines_deg: Option<String>,
    /// Constant-ã_y levels, m/s²: a list.
    #[arg(long)]
    ay_levels: Option<String>,
    /// Pseudo longitudinal acceleration, m/s² (+0.5 power-on, −0.5 power-off).
    #[arg(long, allow_negative_numbers = true)]
    longitudinal_acceleration: Option<f64>,
    /// Include per-wheel data.
    #[arg(long)]
    wheels: bool,
    /// A `.tir` file (Magic Formula 6.1 / 6.2) to put on all four wheels, at the
    /// file's pressure.
    #[arg(long)]
    tir: Option<std::path::PathBuf>,
    /// Where to write the JSON; standard output when omitted.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

fn main() -> ExitCode {
    let mut cli = Cli::parse();
    match cli.command.take().unwrap_or(Command::Serve) {
        Command::Map(args) => report("map", map(&args, cli.max_solves)),
        Command::Ymd(args) => report("ymd", ymd(&args, cli.max_solves)),
        Command::Sensitivity(args) => report("sensitivity", sensitivity(&args)),
        Command::Analyze(args) => report("analyze", analyze(&args)),
        Command::Kinematics(args) => report("kinematics", kinematics(&args)),
        Command::Simulate(args) => report("simulate", simulate(&args)),
        Command::Tire(TireCommand::Curves(args)) => report("tire curves", tire_curves(&args)),
        Command::Openapi => {
            print!("{}", gripmap::api::openapi::yaml());
            ExitCode::SUCCESS
        }
        Command::Presets => {
            for p in gripmap::setup::presets() {
                println!("{:<10} {}", p.id, p.description);
            }
            ExitCode::SUCCESS
        }
        Command::Db(command) => report("db", library_command(&cli, |lib| command.run(lib))),
        Command::Token(command) => report("token", library_command(&cli, |lib| command.run(lib))),
        Command::Serve => match serve(&cli) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("gripmap: {e}");
                ExitCode::FAILURE
            }
        },
    }
}

/// `gripmap map`: the typed request body from the options, validated and computed
/// as the service would, with a progress bar on a terminal.
fn map(args: &MapArgs, max_solves: u64) -> Result<(), String> {
    let grid = gripmap::cli::GridOptions {
        speeds: args.speeds.clone(),
        steer_deg: args.steer_deg.clone(),
        steer_lines_deg: args.steer_lines_deg.clone(),
        ay_levels: args.ay_levels.clone(),
        longitudinal_acceleration: args.longitudinal_acceleration,
        wheels: args.wheels,
    };
    let mut body = gripmap::cli::map_body(car(&args.preset, &args.setup)?, &grid)?;
    if let Some(path) = &args.tir {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let tyre = gripmap::cli::tir_tyre(&path.display().to_string(), text)?;
        gripmap::cli::put_on_all_wheels(&mut body, tyre)?;
    }
    let parsed = body
        .validate(max_solves, &no_library())
        .map_err(|e| describe(&e))?;
    // Hidden when standard error is not a terminal.
    let bar = indicatif::ProgressBar::new(0).with_message("speed lines");
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let map = gripmap::map::compute(&parsed.request, &progress, &|| false)
        .map_err(|_| "the computation was cancelled".to_owned())?;
    bar.finish_and_clear();
    let json =
        gripmap::api::map::render_json(&parsed.request, &map, parsed.wheels, parsed.quantities)
            .map_err(|e| format!("writing the MAP: {e}"))?;
    write_out(&args.out, &json)
}

/// `gripmap ymd`: the `/v1/ymd` body from the options, validated and computed as the
/// service would, with a progress bar on a terminal.
fn ymd(args: &YmdArgs, max_solves: u64) -> Result<(), String> {
    let body = gripmap::cli::ymd_body(
        car(&args.preset, &args.setup)?,
        args.u,
        &args.beta_deg,
        &args.steer_deg,
        args.longitudinal_acceleration,
        args.wheels,
    )?;
    let parsed = body
        .validate(max_solves, &no_library())
        .map_err(|e| describe(&e))?;
    let bar = indicatif::ProgressBar::new(0).with_message("constant-β lines");
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let diagram = gripmap::ymd::compute(&parsed.request, &progress, &|| false)
        .map_err(|_| "the computation was cancelled".to_owned())?;
    bar.finish_and_clear();
    let json = gripmap::api::ymd::render_json(&parsed, &diagram)
        .map_err(|e| format!("writing the diagram: {e}"))?;
    write_out(&args.out, &json)
}

/// `gripmap sensitivity`: the `/v1/sensitivity` body from the options, validated and
/// computed as the service would.
fn sensitivity(args: &SensitivityArgs) -> Result<(), String> {
    let points = args
        .points
        .iter()
        .flatten()
        .map(|p| gripmap::cli::sensitivity_point(p))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| format!("--points: {e}"))?;
    let body = gripmap::cli::sensitivity_body(
        car(&args.preset, &args.setup)?,
        args.speeds.as_deref(),
        args.steer_deg.as_deref(),
        args.longitudinal_acceleration,
        args.fields.clone(),
        args.points.is_some().then_some(points),
    )?;
    let parsed = body.validate(&no_library()).map_err(|e| describe(&e))?;
    let answer = gripmap::api::sensitivity::answer(&parsed, &|| false)
        .map_err(|_| "the computation was cancelled".to_owned())?;
    let text = match args.format {
        TableFormat::Json => {
            serde_json::to_string(&answer).map_err(|e| format!("writing the answer: {e}"))?
        }
        TableFormat::Table => gripmap::cli::sensitivity_table(&answer),
    };
    write_out(&args.out, text.as_bytes())
}

/// Exit code 0, or the error on standard error and exit code 2.
fn report(command: &str, result: Result<(), String>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gripmap {command}: {e}");
            ExitCode::from(2)
        }
    }
}

/// The car of a command: a preset id, or a set-up file read and validated (its
/// errors name the file and the field).
fn car(
    preset: &Option<String>,
    setup: &Option<std::path::PathBuf>,
) -> Result<gripmap::cli::Car, String> {
    match (preset, setup) {
        (Some(id), _) => Ok(gripmap::cli::Car::Preset(id.clone())),
        (None, Some(path)) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let setup = gripmap::request::parse_setup(&text)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            Ok(gripmap::cli::Car::SetUp(Box::new(setup)))
        }
        (None, None) => Err("give --preset or --setup".to_owned()),
    }
}

/// Writes `bytes` to `out`, or to standard output.
fn write_out(out: &Option<std::path::PathBuf>, bytes: &[u8]) -> Result<(), String> {
    match out {
        Some(path) => std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display())),
        None => {
            use std::io::Write;
            std::io::stdout()
                .write_all(bytes)
                .map_err(|e| e.to_string())
        }
    }
}

/// `gripmap analyze`: the request body from the options, analysed as the service would.
fn analyze(args: &AnalyzeArgs) -> Result<(), String> {
    let body = gripmap::cli::analyze_body(
        car(&args.preset, &args.setup)?,
        args.speeds.clone(),
        args.speeds_kmh.clone(),
        args.lateral_acceleration,
        args.lateral_force,
    );
    let (analysis, _) = body.analyze(&no_library()).map_err(|e| describe(&e))?;
    let mut json = serde_json::to_vec_pretty(&analysis).map_err(|e| e.to_string())?;
    json.push(b'\n');
    write_out(&None, &json)
}

/// `gripmap simulate`: the request body from the options, simulated as the service
/// would.
fn simulate(args: &SimulateArgs) -> Result<(), String> {
    let options = gripmap::cli::SimulateOptions {
        u: args.u,
        delta_deg: args.delta_deg,
        manoeuvre: args.manoeuvre.clone(),
        duration_s: args.duration_s,
        output_step_s: args.output_step_s,
        rtol: args.rtol,
        longitudinal_acceleration: args.longitudinal_acceleration,
    };
    let body = gripmap::cli::simulate_body(car(&args.preset, &args.setup)?, &options)?;
    let v = body.validate(&no_library()).map_err(|e| describe(&e))?;
    let result = gripmap::simulate::simulate(&v.setup, &v.simulation, &|| false)
        .map_err(|e| e.to_string())?;
    let bytes = match args.format {
        Format::Json => {
            let mut json = serde_json::to_vec(&result).map_err(|e| e.to_string())?;
            json.push(b'\n');
            json
        }
        Format::Csv => gripmap::simulate::csv::to_csv(&result).into_bytes(),
    };
    write_out(&args.out, &bytes)
}

/// `gripmap kinematics`: the channels of a CSV log, as CSV.
fn kinematics(args: &KinematicsArgs) -> Result<(), String> {
    use gripmap::analysis::{KinematicsOptions, channels, parse_csv, to_csv};
    let text =
        std::fs::read_to_string(&args.log).map_err(|e| format!("{}: {e}", args.log.display()))?;
    let samples = parse_csv(&text).map_err(|e| e.to_string())?;
    let options = KinematicsOptions {
        mass: args.mass,
        yaw_inertia: args.yaw_inertia,
        r_dot_window_s: args.r_dot_window_s,
    };
    let channels = channels(&samples, &options).map_err(|e| e.to_string())?;
    write_out(&args.out, to_csv(&channels).as_bytes())
}

/// `gripmap tire curves`: the curves body of the file's tyre, evaluated as the service
/// would.
fn tire_curves(args: &CurvesArgs) -> Result<(), String> {
    let text =
        std::fs::read_to_string(&args.file).map_err(|e| format!("{}: {e}", args.file.display()))?;
    let tyre = gripmap::cli::tir_tyre(&args.file.display().to_string(), text)?;
    let body = gripmap::cli::curves_body(tyre, args.fz.clone(), args.pressure);
    let curves = body.curves().map_err(|e| describe(&e))?;
    let bytes = match args.format {
        Format::Json => {
            let mut json = serde_json::to_vec(&curves).map_err(|e| e.to_string())?;
            json.push(b'\n');
            json
        }
        Format::Csv => gripmap::cli::curves_csv(&curves).into_bytes(),
    };
    write_out(&args.out, &bytes)
}

/// An error with every field it names, one per line.
fn describe(e: &gripmap::request::RequestError) -> String {
    let gripmap::request::RequestError::Invalid(fields) = e else {
        return e.to_string();
    };
    let mut text = format!("{} field(s) wrong:", fields.len());
    for f in fields {
        text.push_str(&format!("\n  {}: {}", f.path, f.message));
    }
    text
}

/// Runs a library command on `--db` / `--database-url` and prints its output.
fn library_command<F>(
    cli: &Cli,
    run: impl FnOnce(gripmap::library::Library) -> F,
) -> Result<(), String>
where
    F: std::future::Future<Output = Result<String, gripmap::library::LibraryError>>,
{
    use gripmap::library::{Library, Location};
    let location =
        Location::from_args(cli.db.clone(), cli.database_url.clone()).map_err(|e| e.to_string())?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| e.to_string())?;
    let output = runtime.block_on(async {
        // `db migrate` migrates itself; every other command needs the schema.
        let library = Library::connect(&location).await?;
        let out = run(library.clone()).await;
        library.close().await;
        out
    });
    print!("{}", output.map_err(|e| e.to_string())?);
    Ok(())
}

/// The library `serve` runs: the one named by `--db` / `--database-url` (failing to
/// open it is fatal), else the default SQLite file (failing to open it is a warning:
/// the service computes as before and the library answers 503, so a read-only
/// container still serves), with the bootstrap admin token hashed in.
async fn open_library(
    cli: &Cli,
    local: SocketAddr,
) -> std::io::Result<Option<gripmap::api::access::LibraryService>> {
    use gripmap::library::{Library, Location};
    let explicit = cli.db.is_some() || cli.database_url.is_some();
    let opened = match Location::from_args(cli.db.clone(), cli.database_url.clone()) {
        Ok(location) => Library::open(&location).await.map(|l| (l, location)),
        Err(e) => Err(e),
    };
    let (library, location) = match opened {
        Ok(opened) => opened,
        Err(e) if !explicit && !cli.service.require_token_for_compute => {
            tracing::warn!(error = %e, "running without the set-up library");
            return Ok(None);
        }
        Err(e) => return Err(std::io::Error::other(e.to_string())),
    };
    if let Some(token) = &cli.service.bootstrap_admin_token {
        if token.chars().count() < gripmap::library::tokens::MIN_BOOTSTRAP_CHARS {
            return Err(std::io::Error::other(format!(
                "GRIPMAP_BOOTSTRAP_ADMIN_TOKEN has fewer than {} characters",
                gripmap::library::tokens::MIN_BOOTSTRAP_CHARS
            )));
        }
        if library
            .bootstrap_admin(token)
            .await
            .map_err(std::io::Error::other)?
        {
            tracing::info!("bootstrap admin token added to the library");
        }
    }
    tracing::info!(library = %location, "set-up library open");
    Ok(Some(gripmap::api::access::LibraryService::new(
        library,
        local.ip().is_loopback(),
        cli.service.require_token_for_compute,
        cli.service.trust_proxy,
    )))
}

/// Serves on `--addr` until a shutdown signal, then lets open requests finish within
/// the grace period. Every option is checked before "listening" is printed.
fn serve(cli: &Cli) -> std::io::Result<()> {
    init_logs(cli.service.log_format);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    let mut config = cli.config();
    let served = runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind(cli.addr).await?;
        let local = listener.local_addr()?;
        if config.allowed_hosts.is_empty() {
            config.allowed_hosts = default_allowed_hosts(local);
        }
        let library = open_library(cli, local).await?;
        let router = gripmap::api::app_with_library(config, library)?;
        println!("gripmap listening on http://{local}");
        serve_on(listener, router, cli.service.server(), shutdown_signal()).await;
        Ok(())
    });
    // Connections still open after the grace period are dropped here.
    runtime.shutdown_timeout(Duration::from_millis(100));
    served
}

/// Logs on standard error at `info` (memory-serve's per-file start-up lines at `warn`),
/// or as `RUST_LOG` says; colours only on a terminal.
fn init_logs(format: LogFormat) {
    use std::io::IsTerminal;
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,memory_serve=warn"));
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal());
    match format {
        LogFormat::Text => builder.init(),
        LogFormat::Json => builder
            .json()
            .flatten_event(true)
            .with_current_span(false)
            .with_span_list(false)
            .init(),
    }
}

/// Resolves on Ctrl-C or (on Unix) SIGTERM.
async fn shutdown_signal() {
    let ctrl_c = async {
        if let Err(e) = tokio::signal::ctrl_c().await {
            eprintln!("gripmap: cannot listen for Ctrl-C: {e}");
            std::future::pending::<()>().await;
        }
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(e) => {
                eprintln!("gripmap: cannot listen for SIGTERM: {e}");
                std::future::pending::<()>().await;
            }
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => {}
        () = terminate => {}
    }
    eprintln!("gripmap: shutting down");
}

/// The saved versions a command-line request can name: none (the command line reads
/// no library for compute; a body naming `saved` is refused by name).
fn no_library() -> gripmap::request::saved::SavedSetUps {
    gripmap::request::saved::SavedSetUps::default()
}
