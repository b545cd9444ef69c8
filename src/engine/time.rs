//! Wall-clock helpers without a date crate: unix ms and a compact UTC stamp for run ids.
use std::time::{SystemTime, UNIX_EPOCH};

/// Environment variable (testkit builds only) that fixes [`unix_ms`], to test a clock that
/// goes backwards.
#[cfg(any(test, feature = "testkit"))]
pub const FAKE_CLOCK_ENV: &str = "DAG_FAKE_CLOCK_MS";

/// Milliseconds since the Unix epoch.
pub fn unix_ms() -> u64 {
    #[cfg(any(test, feature = "testkit"))]
    if let Some(ms) = std::env::var(FAKE_CLOCK_ENV)
        .ok()
        .and_then(|v| v.parse().ok())
    {
        return ms;
    }
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_millis() as u64)
        .unwrap_or(0)
}

/// `YYYYMMDDTHHMMSS.mmmZ` for a unix-ms instant (Howard Hinnant's civil-from-days).
pub fn utc_stamp(ms: u64) -> String {
    let secs = ms / 1000;
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!(
        "{y:04}{m:02}{d:02}T{:02}{:02}{:02}.{:03}Z",
        rem / 3600,
        (rem % 3600) / 60,
        rem % 60,
        ms % 1000
    )
}

/// This machine's host name (from the kernel; `unknown` if unreadable).
pub fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|_| "unknown".into())
}

#[cfg(test)]
mod tests {
    #[test]
    fn utc_stamp_matches_known_instants() {
        assert_eq!(super::utc_stamp(0), "19700101T000000.000Z");
        // 2026-12-12T07:40:05Z = 1797061205 s (checked with `date -u -d @1797061205`).
        assert_eq!(super::utc_stamp(1_797_061_205_123), "20261212T074005.123Z");
    }
}
