//! `pursue fmt [--check] FILE...`: the formatter of the editor (`pursue_ide::format`), on
//! files. A file with syntax errors is left alone and reported.

use std::path::PathBuf;

use crate::exit;

pub(crate) fn run(files: &[PathBuf], check: bool) -> u8 {
    let mut status = exit::OK;
    for path in files {
        let text = match std::fs::read_to_string(path) {
            Ok(text) => text,
            Err(error) => {
                eprintln!("error: cannot read {}: {error}", path.display());
                return exit::USAGE;
            }
        };
        let Some(formatted) = pursue_ide::format::format(&text) else {
            eprintln!(
                "error: {} has syntax errors and was not formatted (see `pursue check`)",
                path.display()
            );
            status = exit::FAILED;
            continue;
        };
        if formatted == text {
            continue;
        }
        if check {
            outln!("would reformat {}", path.display());
            status = exit::FAILED;
        } else if let Err(error) = std::fs::write(path, formatted) {
            eprintln!("error: cannot write {}: {error}", path.display());
            return exit::USAGE;
        }
    }
    status
}
