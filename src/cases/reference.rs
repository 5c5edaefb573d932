//! The reference data the cases compare with, parsed from the copies in
//! `assets/reference/` (see its README for sources and licences).

/// Ghia, Ghia & Shin (1982)'s tables, as printed (`assets/reference/ghia_cavity.dat`).
const GHIA: &str = include_str!("../../assets/reference/ghia_cavity.dat");

/// The Reynolds numbers of Ghia's columns.
pub const GHIA_REYNOLDS: [f64; 7] = [100.0, 400.0, 1000.0, 3200.0, 5000.0, 7500.0, 10000.0];

/// Points (position, velocity) along a centre line.
pub type Profile = Vec<(f64, f64)>;

/// Ghia et al.'s centre-line velocities at Reynolds number `re` (one of [`GHIA_REYNOLDS`]):
/// (y, u) on the vertical centre line (table I) and (x, v) on the horizontal one (table II).
/// The misprint the file's header names (table I, y = 0.4531, Re = 3200: −0.86636 for
/// −0.08636) is corrected.
pub fn ghia(re: f64) -> Option<(Profile, Profile)> {
    let column = GHIA_REYNOLDS.iter().position(|&r| r == re)? + 1;
    let (mut tables, mut table) = (Vec::new(), None::<Vec<(f64, f64)>>);
    for line in GHIA.lines().map(str::trim) {
        if line.starts_with("# table") {
            tables.extend(table.take());
            table = Some(Vec::new());
        } else if !line.starts_with('#')
            && !line.is_empty()
            && let Some(rows) = table.as_mut()
        {
            let cells: Vec<f64> = line.split_whitespace().filter_map(|c| c.parse().ok()).collect();
            let mut value = cells[column];
            if tables.is_empty() && cells[0] == 0.4531 && re == 3200.0 && value == -0.86636 {
                value = -0.08636;
            }
            rows.push((cells[0], value));
        }
    }
    tables.extend(table);
    let mut tables = tables.into_iter();
    Some((tables.next()?, tables.next()?))
}

/// Surge-front data of a dam break: (T, Z) rows of `text`, lines with `#` being comments.
fn front(text: &str) -> Vec<(f64, f64)> {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .filter_map(|l| {
            let mut cells = l.split_whitespace().filter_map(|c| c.parse().ok());
            Some((cells.next()?, cells.next()?))
        })
        .collect()
}

/// The dam-break surge front against time, T = t √(2g/a), Z = z/a, for a column of width a
/// and height 2a: Martin & Moyce (1952) at a = 1.125 in and 2.25 in, and Koshizuka & Oka
/// (1996), each with its label.
pub fn dam_break_front() -> Vec<(&'static str, Vec<(f64, f64)>)> {
    vec![
        ("Martin & Moyce 1952, a = 1.125 in", front(include_str!("../../assets/reference/dambreak_mm_data_1.txt"))),
        ("Martin & Moyce 1952, a = 2.25 in", front(include_str!("../../assets/reference/dambreak_mm_data_2.txt"))),
        ("Koshizuka & Oka 1996", front(include_str!("../../assets/reference/dambreak_ko_data.txt"))),
    ]
}

/// Incompact3d's 512³ DNS of the 3D Taylor-Green vortex at Re = 1600 (Dairay et al. 2017):
/// rows (t, E_k, −dE_k/dt, ε), t = 0 to 20 by 0.02.
pub fn tgv3d_dns() -> Vec<[f64; 4]> {
    include_str!("../../assets/reference/tgv3d_re1600_dns.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| {
            let cells: Vec<f64> = l.split_whitespace().filter_map(|c| c.parse().ok()).collect();
            (cells.len() == 4).then(|| [cells[0], cells[1], cells[2], cells[3]])
        })
        .collect()
}

/// Comte-Bellot & Corrsin (1971)'s energy spectra (`assets/reference/cbc_spectrum.dat`):
/// rows of k [1/cm] and E(k) [cm³/s²] at the three stations tU0/M = 42, 98 and 171; a zero is
/// below the measured range.
pub fn comte_bellot_corrsin() -> Vec<[f64; 4]> {
    include_str!("../../assets/reference/cbc_spectrum.dat")
        .lines()
        .map(str::trim)
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| {
            let cells: Vec<f64> = l.split_whitespace().map(|c| c.parse().expect("a number")).collect();
            [cells[0], cells[1], cells[2], cells[3]]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ghia_tables_have_their_rows_and_the_misprint_is_corrected() {
        let (u, v) = ghia(100.0).unwrap();
        assert_eq!((u.len(), v.len()), (17, 17));
        assert_eq!(u[0], (1.0, 1.0));
        assert_eq!(u[8], (0.5, -0.20581));
        assert_eq!(v[8], (0.5, 0.05454));
        let (u, _) = ghia(3200.0).unwrap();
        assert_eq!(u[9], (0.4531, -0.08636));
        assert!(ghia(250.0).is_none());
    }

    #[test]
    fn the_dam_break_data_are_read() {
        let data = dam_break_front();
        assert_eq!(data.len(), 3);
        assert_eq!(data[0].1[0], (0.849, 1.245));
        assert_eq!(data[2].1[0], (0.0, 1.0));
        assert!(data.iter().all(|(_, rows)| rows.len() > 5));
    }

    #[test]
    fn the_tgv3d_dns_is_read() {
        let rows = tgv3d_dns();
        assert_eq!(rows.len(), 1001);
        assert_eq!(rows[0], [0.0, 0.125, 0.46875e-3, 0.46875e-3]);
        let peak = rows.iter().map(|r| r[2]).fold(0.0, f64::max);
        assert!((peak - 0.01286).abs() < 5e-5, "{peak}");
    }
}
