//! `nsb`: run NSB / LCS / MSC scenarios from TOML files. See `nsb --help`.

fn main() -> std::process::ExitCode {
    nsb_cli::cli::main()
}
