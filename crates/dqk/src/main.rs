//! The `dqk` binary: all logic lives in the `dqk` library; see `dqk --help`.

fn main() -> std::process::ExitCode {
    let code = dqk::run(
        std::env::args_os(),
        &mut std::io::stdin().lock(),
        &mut std::io::stdout().lock(),
        &mut std::io::stderr().lock(),
    );
    std::process::ExitCode::from(code)
}
