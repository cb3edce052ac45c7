//! The JSON Lines driver every `--input` subcommand shares: one output line per input line,
//! in order, streamed (one reused line buffer, buffered output, constant memory).
//!
//! A line that cannot be answered — not JSON, a missing key, a wrong count, a non-unit
//! quaternion, an empty line — is answered with `{"error":"line N: ..."}` on its own output
//! line and the run goes on; the caller ends with exit code 1 when any line failed.

use std::io::{BufRead, Write};

use crate::error::CliError;

/// How answers are printed.
///
/// ```
/// use dqk::jsonl::Format;
/// assert_ne!(Format::Json, Format::Text);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// One JSON object per answer (the scripting contract).
    Json,
    /// A human-readable table (`--text`): a header, then rows.
    Text,
}

/// One subcommand's per-line work: parse and answer a line, then print the last answer.
///
/// The answer lives inside the task (so buffers are reused from line to line); the driver
/// calls [`LineTask::answer_line`] and, when it succeeded, one of the `write_*` methods,
/// which append to a reused byte buffer the driver writes out in 64 KiB pieces. One-shot
/// commands use the same methods, so both modes print the same objects.
///
/// ```
/// use dqk::jsonl::{Format, LineTask, run_lines};
/// use std::io::Write;
/// /// Doubles `{"x": number}`.
/// struct Double(f64);
/// impl LineTask for Double {
///     fn answer_line(&mut self, line: &str) -> Result<(), String> {
///         let v: serde_json::Value = serde_json::from_str(line).map_err(|e| e.to_string())?;
///         self.0 = 2.0 * v["x"].as_f64().ok_or("missing `x`")?;
///         Ok(())
///     }
///     fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
///         write!(out, "{{\"y\":{}}}", self.0)
///     }
///     fn write_text_header(&self, out: &mut Vec<u8>, _: bool) -> std::io::Result<()> {
///         writeln!(out, "y")
///     }
///     fn write_text(&self, out: &mut Vec<u8>, _: Option<usize>) -> std::io::Result<()> {
///         writeln!(out, "{}", self.0)
///     }
/// }
/// let mut out = Vec::new();
/// let input = "{\"x\":1}\nnope\n{\"x\":2.5}\n";
/// let summary = run_lines(&mut Double(0.0), input.as_bytes(), &mut out, Format::Json).unwrap();
/// assert_eq!((summary.lines, summary.failed, summary.first_failure), (3, 1, Some(2)));
/// let text = String::from_utf8(out).unwrap();
/// let lines: Vec<&str> = text.lines().collect();
/// assert_eq!(lines[0], "{\"y\":2}");
/// assert!(lines[1].starts_with("{\"error\":\"line 2: "));
/// assert_eq!(lines[2], "{\"y\":5}");
/// ```
pub trait LineTask {
    /// Parses one input line (without its line break) and computes its answer.
    ///
    /// # Errors
    /// The message to print on the line's output line.
    fn answer_line(&mut self, line: &str) -> Result<(), String>;

    /// Writes the last answer as one JSON object, without a line break.
    ///
    /// # Errors
    /// Errors of the writer.
    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()>;

    /// Writes the text table's header; `with_line` adds an input-line column.
    ///
    /// # Errors
    /// Errors of the writer.
    fn write_text_header(&self, out: &mut Vec<u8>, with_line: bool) -> std::io::Result<()>;

    /// Writes the last answer as table rows (each ending in a line break), tagged with the
    /// input line number when there is one.
    ///
    /// # Errors
    /// Errors of the writer.
    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()>;
}

/// What a [`run_lines`] run saw.
///
/// ```
/// let s = dqk::jsonl::RunSummary::default();
/// assert_eq!((s.lines, s.failed, s.first_failure), (0, 0, None));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RunSummary {
    /// Input lines read.
    pub lines: usize,
    /// Lines answered with an error.
    pub failed: usize,
    /// The (1-based) number of the first line that failed.
    pub first_failure: Option<usize>,
}

/// Answers every line of `input` in order on `out` (see the module documentation), then
/// flushes `out`. Line breaks may be `\n` or `\r\n`; a last line without a break counts.
/// Whitespace-only lines are answered with an error line (one output line per input line).
///
/// # Errors
/// [`CliError::Io`] when reading or writing fails; line errors are not errors of the run
/// (they are counted in the [`RunSummary`]).
///
/// ```
/// # use dqk::jsonl::{Format, LineTask, run_lines};
/// # use std::io::Write;
/// # struct Echo;
/// # impl LineTask for Echo {
/// #     fn answer_line(&mut self, _: &str) -> Result<(), String> { Ok(()) }
/// #     fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> { write!(out, "{{}}") }
/// #     fn write_text_header(&self, _: &mut Vec<u8>, _: bool) -> std::io::Result<()> { Ok(()) }
/// #     fn write_text(&self, _: &mut Vec<u8>, _: Option<usize>) -> std::io::Result<()> { Ok(()) }
/// # }
/// let mut out = Vec::new();
/// let s = run_lines(&mut Echo, "{}\r\n\n{}".as_bytes(), &mut out, Format::Json).unwrap();
/// assert_eq!((s.lines, s.failed), (3, 1));
/// assert_eq!(String::from_utf8(out).unwrap().lines().count(), 3);
/// ```
pub fn run_lines<T: LineTask + ?Sized>(
    task: &mut T,
    mut input: impl BufRead,
    mut out: impl Write,
    format: Format,
) -> Result<RunSummary, CliError> {
    let mut summary = RunSummary::default();
    let mut line_in = Vec::with_capacity(256);
    let mut line_out = Vec::with_capacity(FLUSH_AT + 4096);
    if format == Format::Text {
        task.write_text_header(&mut line_out, true)
            .map_err(CliError::stdout)?;
    }
    loop {
        line_in.clear();
        let read = input
            .read_until(b'\n', &mut line_in)
            .map_err(|source| CliError::Io {
                what: format!("cannot read input line {}", summary.lines + 1),
                source,
            })?;
        if read == 0 {
            break;
        }
        summary.lines += 1;
        let number = summary.lines;
        let result = match std::str::from_utf8(trim_line_break(&line_in)) {
            Err(e) => Err(format!("not UTF-8 text ({e})")),
            Ok(text) if text.trim().is_empty() => {
                Err("empty line (expected a JSON object)".to_owned())
            }
            Ok(text) => task.answer_line(text),
        };
        match (result, format) {
            (Ok(()), Format::Json) => {
                task.write_json(&mut line_out).map_err(CliError::stdout)?;
                line_out.push(b'\n');
            }
            (Ok(()), Format::Text) => task
                .write_text(&mut line_out, Some(number))
                .map_err(CliError::stdout)?,
            (Err(message), _) => {
                summary.failed += 1;
                summary.first_failure.get_or_insert(number);
                write_error_line(&mut line_out, number, &message, format);
            }
        }
        if line_out.len() >= FLUSH_AT {
            out.write_all(&line_out).map_err(CliError::stdout)?;
            line_out.clear();
        }
    }
    out.write_all(&line_out).map_err(CliError::stdout)?;
    out.flush().map_err(CliError::stdout)?;
    Ok(summary)
}

/// Answers are collected in one buffer and written out when it holds this many bytes.
const FLUSH_AT: usize = 1 << 16;

fn trim_line_break(line: &[u8]) -> &[u8] {
    let line = line.strip_suffix(b"\n").unwrap_or(line);
    line.strip_suffix(b"\r").unwrap_or(line)
}

/// Appends the error answer of input line `number`: `{"error":"line N: ..."}` (JSON) or
/// `line N: ...` (text), with its line break.
pub(crate) fn write_error_line(out: &mut Vec<u8>, number: usize, message: &str, format: Format) {
    let message = format!("line {number}: {message}");
    match format {
        Format::Json => {
            out.extend_from_slice(b"{\"error\":");
            // Serialising a string into a Vec cannot fail.
            let _ = serde_json::to_writer(&mut *out, &message);
            out.extend_from_slice(b"}\n");
        }
        Format::Text => {
            out.extend_from_slice(message.as_bytes());
            out.push(b'\n');
        }
    }
}

/// Prints a one-shot answer the way [`run_lines`] prints a line's: one JSON object and a
/// line break, or the text header and rows (without the line column); then flushes.
pub(crate) fn write_one<T: LineTask + ?Sized>(
    task: &T,
    mut out: impl Write,
    format: Format,
) -> Result<(), CliError> {
    let mut buffer = Vec::with_capacity(1024);
    match format {
        Format::Json => {
            task.write_json(&mut buffer).map_err(CliError::stdout)?;
            buffer.push(b'\n');
        }
        Format::Text => {
            task.write_text_header(&mut buffer, false)
                .map_err(CliError::stdout)?;
            task.write_text(&mut buffer, None)
                .map_err(CliError::stdout)?;
        }
    }
    out.write_all(&buffer).map_err(CliError::stdout)?;
    out.flush().map_err(CliError::stdout)
}
