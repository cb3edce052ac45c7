//! The command line: clap definitions and the dispatch from arguments to tasks.

use std::io::{BufRead, Write};

use clap::{Args, Parser, Subcommand};

use crate::error::CliError;
use crate::fk::FkTask;
use crate::ik::{IkOptions, IkTask, NumericTask};
use crate::jsonl::{self, Format, LineTask};
use crate::pose::{parse_numbers, parse_pose, parse_pose_ur};
use ur_analytic::UrSolver;

/// `dqk`: forward and inverse kinematics of robot arms, with dual quaternions.
#[derive(Debug, Parser)]
#[command(name = "dqk", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Forward kinematics: joint values → tool pose {"translation":[x,y,z],"rotation":[w,x,y,z]}.
    Fk(FkArgs),
    /// Inverse kinematics: tool pose → every joint solution (UR closed form; a numerical
    /// solver for other arms).
    Ik(IkArgs),
}

/// The robot and the frames of its chain.
#[derive(Debug, Args)]
struct RobotArgs {
    /// A built-in model (ur3 ur3e ur5 ur5e ur10 ur10e ur16e ur20 ur30) or a URDF file path.
    #[arg(long, value_name = "ROBOT")]
    robot: String,
    /// Base link of the chain [default: `base` when the robot has it, else the root link].
    #[arg(long, value_name = "LINK")]
    base: Option<String>,
    /// Tip link of the chain [default: `tool0` when the robot has it, else the only leaf].
    #[arg(long, value_name = "LINK")]
    tip: Option<String>,
}

impl RobotArgs {
    fn load(&self) -> Result<chain::Chain, CliError> {
        crate::robot::load(&self.robot, self.base.as_deref(), self.tip.as_deref())
    }
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["joints", "input"])))]
struct FkArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Joint values in radians (metres for prismatic joints), comma-separated.
    #[arg(long, value_name = "q1,..,qn", allow_hyphen_values = true)]
    joints: Option<String>,
    /// JSON Lines input, `-` for standard input: {"joints":[...]} per line.
    #[arg(long, value_name = "FILE|-")]
    input: Option<String>,
    /// Add "pose_ur":[x,y,z,rx,ry,rz] (rotation vector, as a UR controller shows poses).
    #[arg(long)]
    ur: bool,
    /// Print a human-readable table instead of JSON.
    #[arg(long)]
    text: bool,
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["pose", "pose_ur", "input"])))]
struct IkArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Target pose: translation (m) and unit quaternion w,x,y,z (norm within 1e-3 of 1).
    #[arg(long, value_name = "x,y,z,qw,qx,qy,qz", allow_hyphen_values = true)]
    pose: Option<String>,
    /// Target pose as a UR controller gives it: translation (m) and rotation vector (rad).
    #[arg(long, value_name = "x,y,z,rx,ry,rz", allow_hyphen_values = true)]
    pose_ur: Option<String>,
    /// JSON Lines input, `-` for standard input: {"translation":[x,y,z],"rotation":[w,x,y,z]}
    /// per line ({"pose_ur":[x,y,z,rx,ry,rz]} with --ur).
    #[arg(long, value_name = "FILE|-")]
    input: Option<String>,
    /// Sort solutions by joint distance to this configuration; its q6 is used at wrist
    /// singularities.
    #[arg(long, value_name = "q1,..,q6", allow_hyphen_values = true)]
    seed: Option<String>,
    /// Print only the solution nearest the seed (zeros without --seed), each joint at its
    /// 2π variant within the limits nearest the seed.
    #[arg(long, conflicts_with = "all_turns")]
    nearest: bool,
    /// Print every 2π variant of every solution within the joint limits.
    #[arg(long)]
    all_turns: bool,
    /// Input lines carry "pose_ur":[x,y,z,rx,ry,rz] instead of translation and rotation.
    #[arg(long)]
    ur: bool,
    /// Print a human-readable table instead of JSON.
    #[arg(long)]
    text: bool,
}

/// Runs `dqk` with `args` (the program name first) on the given streams and returns the
/// exit code: 0 ok, 1 when an input line or a one-shot computation failed, 2 for bad
/// arguments. Never panics on user input.
///
/// ```
/// let mut out = Vec::new();
/// let mut err = Vec::new();
/// let code = dqk::run(
///     ["dqk", "fk", "--robot", "ur5", "--joints", "0,0,0,0,0,0"],
///     &mut std::io::empty(),
///     &mut out,
///     &mut err,
/// );
/// assert_eq!(code, 0);
/// assert!(String::from_utf8(out).unwrap().starts_with("{\"translation\":"));
/// let code = dqk::run(["dqk", "fk", "--robot", "ur7", "--joints", "0"],
///     &mut std::io::empty(), &mut Vec::new(), &mut err);
/// assert_eq!(code, 2);
/// ```
pub fn run<I, T>(
    args: I,
    stdin: &mut dyn BufRead,
    stdout: &mut dyn Write,
    stderr: &mut dyn Write,
) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let text = e.render().to_string();
            // Nothing more can be done when the message cannot be written.
            let _ = if e.use_stderr() {
                stderr.write_all(text.as_bytes())
            } else {
                stdout.write_all(text.as_bytes())
            };
            return u8::try_from(e.exit_code()).unwrap_or(2);
        }
    };
    let result = match cli.command {
        Command::Fk(args) => run_fk(&args, stdin, stdout, stderr),
        Command::Ik(args) => run_ik(&args, stdin, stdout, stderr),
    };
    match result {
        Ok(code) => code,
        Err(CliError::Io { source, .. }) if source.kind() == std::io::ErrorKind::BrokenPipe => 1,
        Err(e) => {
            let _ = writeln!(stderr, "dqk: error: {e}");
            e.exit_code()
        }
    }
}

fn format_of(text: bool) -> Format {
    if text { Format::Text } else { Format::Json }
}

fn run_fk(
    args: &FkArgs,
    stdin: &mut dyn BufRead,
    stdout: &mut dyn Write,
    stderr: &mut dyn Write,
) -> Result<u8, CliError> {
    let chain = args.robot.load()?;
    let mut task = FkTask::new(chain, args.ur);
    let format = format_of(args.text);
    if let Some(joints) = &args.joints {
        let q = parse_numbers(joints, "--joints").map_err(CliError::Usage)?;
        task.compute(&q).map_err(|e| {
            let names: Vec<&str> = task.chain().joints().iter().map(|j| j.name()).collect();
            CliError::Usage(format!("--{e} ({})", names.join(", ")))
        })?;
        jsonl::write_one(&task, stdout, format)?;
        return Ok(0);
    }
    run_input(
        &mut task,
        args.input.as_deref(),
        stdin,
        stdout,
        stderr,
        format,
    )
}

fn run_ik(
    args: &IkArgs,
    stdin: &mut dyn BufRead,
    stdout: &mut dyn Write,
    stderr: &mut dyn Write,
) -> Result<u8, CliError> {
    let seed = match &args.seed {
        Some(text) => Some(parse_numbers(text, "--seed").map_err(CliError::Usage)?),
        None => None,
    };
    // Validate the pose before the (slower) robot, so typos answer at once.
    let one_shot = match (&args.pose, &args.pose_ur) {
        (Some(p), _) => Some(parse_pose(p).map_err(CliError::Usage)?),
        (None, Some(p)) => Some(parse_pose_ur(p).map_err(CliError::Usage)?),
        (None, None) => None,
    };
    let chain = args.robot.load()?;
    let options = IkOptions {
        seed,
        nearest: args.nearest,
        all_turns: args.all_turns,
        ur_input: args.ur,
    };
    let format = format_of(args.text);
    let usage = |e: String| CliError::Usage(format!("--robot {}: {e}", args.robot.robot));
    match UrSolver::from_chain(&chain) {
        Ok(_) => {
            let mut task = IkTask::new(&chain, options).map_err(usage)?;
            if let Some(pose) = one_shot {
                task.solve(&pose);
                jsonl::write_one(&task, stdout, format)?;
                return Ok(0);
            }
            run_input(
                &mut task,
                args.input.as_deref(),
                stdin,
                stdout,
                stderr,
                format,
            )
        }
        Err(_) => {
            let mut task = NumericTask::new(chain, options).map_err(usage)?;
            if let Some(pose) = one_shot {
                task.solve(&pose).map_err(CliError::Failed)?;
                jsonl::write_one(&task, stdout, format)?;
                return Ok(0);
            }
            run_input(
                &mut task,
                args.input.as_deref(),
                stdin,
                stdout,
                stderr,
                format,
            )
        }
    }
}

/// The `--input FILE|-` mode shared by every subcommand.
fn run_input(
    task: &mut dyn LineTask,
    input: Option<&str>,
    stdin: &mut dyn BufRead,
    stdout: &mut dyn Write,
    stderr: &mut dyn Write,
    format: Format,
) -> Result<u8, CliError> {
    let out = stdout;
    let summary = match input {
        None | Some("-") => jsonl::run_lines(task, stdin, out, format)?,
        Some(path) => {
            let file = std::fs::File::open(path)
                .map_err(|e| CliError::Usage(format!("--input: cannot open {path}: {e}")))?;
            let reader = std::io::BufReader::with_capacity(1 << 16, file);
            jsonl::run_lines(task, reader, out, format)?
        }
    };
    if summary.failed == 0 {
        return Ok(0);
    }
    let first = summary.first_failure.unwrap_or(0);
    let _ = writeln!(
        stderr,
        "dqk: {} of {} input lines failed (first: line {first})",
        summary.failed, summary.lines
    );
    Ok(1)
}
