//! Schedules: a CSV of time and values ([`TimeTable`]), the control schedule applied with a
//! zero-order hold ([`ControlSchedule`]); the autopilot's command schedule reads the same form.
//!
//! Format: a header `t_s,<control names...>` naming any subset of the aircraft's controls
//! (columns not named keep their base value), then rows with strictly increasing times.
//! Lines starting with `#` and blank lines are ignored.

use thiserror::Error;

use crate::model::aircraft::VarInfo;

/// A malformed schedule file.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("{what}, line {line}: {message}")]
pub struct ScheduleError {
    /// Which kind of schedule (`control schedule`, `command schedule`).
    pub what: &'static str,
    /// 1-based line number.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// A CSV of rows in time, the common form of every schedule: a header `t_s,<names...>`,
/// then rows of finite numbers with strictly increasing times. Lines starting with `#` and
/// blank lines are ignored.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeTable {
    /// The value columns' names (after `t_s`).
    pub names: Vec<String>,
    /// Line of the header (1-based), for errors about the columns.
    pub header_line: usize,
    /// Row times, s, strictly increasing.
    pub times_s: Vec<f64>,
    /// Row values, `times_s.len() × names.len()`.
    pub values: Vec<f64>,
}

impl TimeTable {
    /// Parse `text`; errors are labelled `what` (e.g. `control schedule`) with the line.
    pub fn parse_csv(text: &str, what: &'static str) -> Result<TimeTable, ScheduleError> {
        let err = |line: usize, message: String| ScheduleError {
            what,
            line,
            message,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hline, header) = lines
            .next()
            .ok_or_else(|| err(1, "empty file: expected a header `t_s,<columns>`".into()))?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        if names[0] != "t_s" {
            return Err(err(
                hline,
                format!("header: first column must be `t_s`, found `{}`", names[0]),
            ));
        }
        let mut times_s = Vec::new();
        let mut values = Vec::new();
        for (ln, l) in lines {
            let cells: Vec<&str> = l.split(',').map(str::trim).collect();
            if cells.len() != names.len() {
                return Err(err(
                    ln,
                    format!("expected {} values, found {}", names.len(), cells.len()),
                ));
            }
            for (c, cell) in cells.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| {
                    err(
                        ln,
                        format!("`{cell}` in column `{}` is not a number", names[c]),
                    )
                })?;
                if !v.is_finite() {
                    return Err(err(
                        ln,
                        format!("column `{}` is not finite ({v})", names[c]),
                    ));
                }
                if c == 0 {
                    if let Some(prev) = times_s.last() {
                        if v <= *prev {
                            return Err(err(
                                ln,
                                format!("time {v} s does not increase (previous {prev} s)"),
                            ));
                        }
                    }
                    times_s.push(v);
                } else {
                    values.push(v);
                }
            }
        }
        if times_s.is_empty() {
            return Err(err(hline, "no rows after the header".into()));
        }
        Ok(TimeTable {
            names: names[1..].iter().map(|n| n.to_string()).collect(),
            header_line: hline,
            times_s,
            values,
        })
    }

    /// The values of the last row with time ≤ `t_s` (the row in force under a zero-order
    /// hold), or `None` before the first row.
    pub fn row_at(&self, t_s: f64) -> Option<&[f64]> {
        let rows = self.times_s.partition_point(|t| *t <= t_s);
        let n = self.names.len();
        (rows > 0).then(|| &self.values[(rows - 1) * n..rows * n])
    }

    /// Row `k`'s values.
    pub fn row(&self, k: usize) -> &[f64] {
        let n = self.names.len();
        &self.values[k * n..(k + 1) * n]
    }
}

/// A parsed control schedule: a [`TimeTable`] whose columns name any subset of the
/// aircraft's controls (columns not named keep their base value).
#[derive(Debug, Clone, PartialEq)]
pub struct ControlSchedule {
    /// Control index of each value column.
    columns: Vec<usize>,
    /// The rows.
    table: TimeTable,
}

impl ControlSchedule {
    /// Parse schedule text for an aircraft with controls `info`.
    pub fn parse_csv(text: &str, info: &[VarInfo]) -> Result<ControlSchedule, ScheduleError> {
        let table = TimeTable::parse_csv(text, "control schedule")?;
        let err = |message: String| ScheduleError {
            what: "control schedule",
            line: table.header_line,
            message,
        };
        let mut columns = Vec::new();
        for n in &table.names {
            let i = info.iter().position(|v| v.name == *n).ok_or_else(|| {
                let known: Vec<_> = info.iter().map(|v| v.name).collect();
                err(format!(
                    "unknown control `{n}` (known: {})",
                    known.join(", ")
                ))
            })?;
            if columns.contains(&i) {
                return Err(err(format!("control `{n}` appears twice")));
            }
            columns.push(i);
        }
        Ok(ControlSchedule { columns, table })
    }

    /// Controls at `t_s`: `base` overridden by the last row with time ≤ `t_s` (zero-order
    /// hold); before the first row, `base` unchanged.
    pub fn apply(&self, t_s: f64, base: &mut [f64]) {
        if let Some(row) = self.table.row_at(t_s) {
            for (c, v) in self.columns.iter().zip(row) {
                base[*c] = *v;
            }
        }
    }

    /// Controls at `t_s` for a schedule of increments: `base` plus the last row with time ≤
    /// `t_s` (zero-order hold); before the first row, `base` unchanged.
    pub fn apply_relative(&self, t_s: f64, base: &mut [f64]) {
        if let Some(row) = self.table.row_at(t_s) {
            for (c, v) in self.columns.iter().zip(row) {
                base[*c] += *v;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::f16_model::CONTROL_INFO;

    #[test]
    fn zero_order_hold_and_errors() {
        let s = ControlSchedule::parse_csv(
            "# doublet\nt_s,elevator_deg\n1.0,-3\n2.0,1\n3,-1\n",
            &CONTROL_INFO,
        )
        .unwrap();
        let mut u = [0.5, -1.0, 0.0, 0.0];
        s.apply(0.5, &mut u);
        assert_eq!(u, [0.5, -1.0, 0.0, 0.0]);
        s.apply(1.0, &mut u);
        assert_eq!(u[1], -3.0);
        s.apply(2.5, &mut u);
        assert_eq!(u[1], 1.0);
        s.apply(99.0, &mut u);
        assert_eq!(u[1], -1.0);
        let mut v = [0.5, -1.0, 0.0, 0.0];
        s.apply_relative(1.5, &mut v);
        assert_eq!(v, [0.5, -4.0, 0.0, 0.0]);
        let bad = |t: &str| ControlSchedule::parse_csv(t, &CONTROL_INFO).unwrap_err();
        assert_eq!(bad("t_s,flaps\n0,1").line, 1);
        assert_eq!(bad("t_s,throttle\n0,1\n0,2").line, 3);
        assert!(bad("t_s,throttle\n0,nan").message.contains("not finite"));
        assert!(bad("t_s,throttle\n0").message.contains("expected 2"));
    }
}
