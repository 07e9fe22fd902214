//! The command lines of the project's binaries (`closed-loop`, `package-fmus`), answered as clap
//! would: `--help` or `-h` anywhere prints the usage and exits 0 before anything runs; a bad
//! argument prints what is wrong and the usage to stderr and exits 2.

use std::process::ExitCode;

/// The parsed arguments, or the exit code to leave with once `--help` or the error is printed.
pub fn arguments<A>(
    program: &str,
    usage: &str,
    parse: impl FnOnce(&[String]) -> Result<A, String>,
) -> Result<A, ExitCode> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!("{usage}");
        return Err(ExitCode::SUCCESS);
    }
    parse(&args).map_err(|e| {
        eprintln!("{program}: {e}\n\n{usage}");
        ExitCode::from(2)
    })
}
