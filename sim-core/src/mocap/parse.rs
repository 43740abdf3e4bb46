//! BVH text → [`Bvh`]: the HIERARCHY (ROOT / JOINT / End Site, OFFSET, CHANNELS in any order
//! and any subset of the six) and the MOTION block (Frames, Frame Time, one frame per line).
//! Every error names the line and says why; no input makes it panic (see the proptest).

use super::limits::{
    MAX_ABS_VALUE, MAX_CHANNELS, MAX_DEPTH, MAX_FILE_BYTES, MAX_FRAMES, MAX_FRAME_TIME, MAX_JOINTS,
    MAX_SECONDS, MAX_VALUES, MIN_FRAME_TIME,
};
use crate::error::Error;
use crate::input::num;

/// One BVH channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation,
}

impl Channel {
    fn parse(word: &str) -> Option<Channel> {
        Some(match word.to_ascii_lowercase().as_str() {
            "xposition" => Channel::Xposition,
            "yposition" => Channel::Yposition,
            "zposition" => Channel::Zposition,
            "xrotation" => Channel::Xrotation,
            "yrotation" => Channel::Yrotation,
            "zrotation" => Channel::Zrotation,
            _ => return None,
        })
    }

    /// The axis (0 = x, 1 = y, 2 = z) and whether it is a rotation.
    pub fn axis(self) -> (usize, bool) {
        match self {
            Channel::Xposition => (0, false),
            Channel::Yposition => (1, false),
            Channel::Zposition => (2, false),
            Channel::Xrotation => (0, true),
            Channel::Yrotation => (1, true),
            Channel::Zrotation => (2, true),
        }
    }
}

/// One joint of the hierarchy (the root has no parent).
#[derive(Debug, Clone, PartialEq)]
pub struct BvhJoint {
    pub name: String,
    pub parent: Option<usize>,
    /// Position relative to the parent joint in the rest pose (file units).
    pub offset: [f32; 3],
    pub channels: Vec<Channel>,
    /// Index of this joint's first channel within a frame's values.
    pub first_channel: usize,
    /// Offset of the End Site below this joint, if it has one.
    pub end_site: Option<[f32; 3]>,
    /// Line of the ROOT / JOINT keyword (for messages).
    pub line: usize,
}

/// A parsed BVH file.
#[derive(Debug, Clone, PartialEq)]
pub struct Bvh {
    /// Joints in file order: a parent always comes before its children.
    pub joints: Vec<BvhJoint>,
    pub frame_time: f32,
    pub frames: usize,
    /// `frames * channel_count` values, frame after frame (degrees and file units).
    pub values: Vec<f32>,
    pub channel_count: usize,
}

impl Bvh {
    /// The values of frame `k`.
    pub fn frame(&self, k: usize) -> &[f32] {
        &self.values[k * self.channel_count..(k + 1) * self.channel_count]
    }

    /// Children of joint `j`.
    pub fn children(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.joints.len()).filter(move |&c| self.joints[c].parent == Some(j))
    }
}

/// Words of the text with their line numbers (1-based).
struct Words<'a> {
    lines: Vec<(usize, Vec<&'a str>)>,
    line: usize,
    word: usize,
}

impl<'a> Words<'a> {
    fn new(lines: &[(usize, &'a str)]) -> Self {
        let lines = lines
            .iter()
            .map(|&(n, l)| (n, l.split_whitespace().collect::<Vec<_>>()))
            .filter(|(_, w)| !w.is_empty())
            .collect();
        Words {
            lines,
            line: 0,
            word: 0,
        }
    }

    /// Line number of the next word (or of the last line at the end).
    fn line_no(&self) -> usize {
        self.lines
            .get(self.line)
            .or(self.lines.last())
            .map_or(1, |l| l.0)
    }

    fn next(&mut self) -> Option<(usize, &'a str)> {
        let (n, words) = self.lines.get(self.line)?;
        let w = (*n, words[self.word]);
        self.word += 1;
        if self.word >= words.len() {
            self.line += 1;
            self.word = 0;
        }
        Some(w)
    }

    /// The remaining words of the current line, joined by single spaces (joint names like
    /// "Bip01 L Thigh"); a trailing "{" is left to be read as a word.
    fn rest_of_line(&mut self) -> Option<(usize, String)> {
        let (n, words) = self.lines.get(self.line)?;
        let mut end = words.len();
        if end > self.word + 1 && words[end - 1] == "{" {
            end -= 1;
        }
        let name = words[self.word..end].join(" ");
        let n = *n;
        if end == words.len() {
            self.line += 1;
            self.word = 0;
        } else {
            self.word = end;
        }
        Some((n, name))
    }

    fn expect(&mut self, what: &str) -> Result<(usize, &'a str), Error> {
        let line = self.line_no();
        self.next()
            .ok_or_else(|| err(line, format!("the file ends where {what} was expected")))
    }

    fn number(&mut self, what: &str) -> Result<f32, Error> {
        let (line, w) = self.expect(what)?;
        value(w).map_err(|why| err(line, format!("{what}: {why}")))
    }
}

fn err(line: usize, msg: impl std::fmt::Display) -> Error {
    Error::parse(format!("BVH line {line}: {msg}"))
}

fn parse_number(w: &str) -> Option<f32> {
    w.parse::<f32>().ok().filter(|v| v.is_finite())
}

/// An OFFSET or channel value: a finite number within [`MAX_ABS_VALUE`]; the error says why
/// (the word is shortened: a line may be one long word).
fn value(w: &str) -> Result<f32, String> {
    let shown: String = w.chars().take(40).collect();
    match w.parse::<f64>() {
        Err(_) => Err(format!("\"{shown}\" is not a number")),
        Ok(x) if x.is_nan() || x.is_infinite() => {
            Err(format!("\"{shown}\" is not a finite number"))
        }
        Ok(x) if x.abs() > MAX_ABS_VALUE as f64 => Err(format!(
            "{} is out of range for a BVH value (at most {} in magnitude)",
            num(x),
            num(MAX_ABS_VALUE)
        )),
        Ok(x) => Ok(x as f32),
    }
}

/// Parse a BVH file's text.
pub fn parse(text: &str) -> Result<Bvh, Error> {
    let text = crate::input::checked_text(text, "BVH file", MAX_FILE_BYTES)?;
    let lines: Vec<(usize, &str)> = text.lines().enumerate().map(|(i, l)| (i + 1, l)).collect();
    let motion_at = lines
        .iter()
        .position(|(_, l)| l.trim().eq_ignore_ascii_case("MOTION"));
    let (head, motion) = match motion_at {
        Some(i) => (&lines[..i], &lines[i + 1..]),
        None => (&lines[..], &lines[lines.len()..]),
    };
    let (joints, channel_count) = parse_hierarchy(head)?;
    if channel_count == 0 {
        return Err(err(
            joints[0].line,
            "the HIERARCHY declares no CHANNELS: there is no motion to read",
        ));
    }
    if motion_at.is_none() {
        let line = lines.last().map_or(1, |l| l.0);
        return Err(err(
            line,
            "the file ends without a MOTION section (truncated?)",
        ));
    }
    let start_line = motion_at.map_or(1, |i| lines[i].0);
    let (frames, frame_time, values) = parse_motion(motion, start_line, channel_count)?;
    Ok(Bvh {
        joints,
        frame_time,
        frames,
        values,
        channel_count,
    })
}

fn parse_hierarchy(lines: &[(usize, &str)]) -> Result<(Vec<BvhJoint>, usize), Error> {
    let mut w = Words::new(lines);
    match w.next() {
        Some((_, h)) if h.eq_ignore_ascii_case("HIERARCHY") => {}
        Some((line, other)) => {
            return Err(err(
                line,
                format!("expected HIERARCHY at the start of a BVH file, found \"{other}\""),
            ))
        }
        None => return Err(err(1, "empty file: expected HIERARCHY")),
    }
    let mut joints: Vec<BvhJoint> = Vec::new();
    // The open braces: Some(joint) for a joint block, None for an End Site block.
    let mut stack: Vec<Option<usize>> = Vec::new();
    let mut channel_count = 0usize;
    let mut pending: Option<(Option<usize>, bool)> = None; // a block header waiting for "{"
    while let Some((line, word)) = w.next() {
        let upper = word.to_ascii_uppercase();
        if let Some((joint, _)) = pending {
            if word != "{" {
                return Err(err(line, format!("expected \"{{\", found \"{word}\"")));
            }
            stack.push(joint);
            pending = None;
            continue;
        }
        match upper.as_str() {
            "ROOT" | "JOINT" => {
                let is_root = upper == "ROOT";
                if is_root && !joints.is_empty() {
                    return Err(err(
                        line,
                        "a second ROOT: only one skeleton per file is supported",
                    ));
                }
                if !is_root && stack.is_empty() {
                    return Err(err(line, "JOINT outside of any ROOT block"));
                }
                let parent = match stack.last() {
                    Some(Some(p)) => Some(*p),
                    Some(None) => return Err(err(line, "a JOINT inside an End Site block")),
                    None => None,
                };
                if stack.len() >= MAX_DEPTH {
                    return Err(err(
                        line,
                        format!("joints nest deeper than the limit of {MAX_DEPTH}"),
                    ));
                }
                if w.line_no() != line || w.lines.get(w.line).is_none() {
                    return Err(err(
                        line,
                        format!("{upper} needs a joint name on the same line"),
                    ));
                }
                let (_, name) = w
                    .rest_of_line()
                    .ok_or_else(|| err(line, "the file ends where a joint name was expected"))?;
                if joints.len() >= MAX_JOINTS {
                    return Err(err(line, format!("more than {MAX_JOINTS} joints")));
                }
                joints.push(BvhJoint {
                    name: name.to_string(),
                    parent,
                    offset: [0.0; 3],
                    channels: Vec::new(),
                    first_channel: channel_count,
                    end_site: None,
                    line,
                });
                pending = Some((Some(joints.len() - 1), false));
            }
            "END" => {
                let (l2, site) = w.expect("\"Site\" after End")?;
                if !site.eq_ignore_ascii_case("SITE") {
                    return Err(err(
                        l2,
                        format!("expected \"Site\" after End, found \"{site}\""),
                    ));
                }
                match stack.last() {
                    Some(Some(_)) => pending = Some((None, true)),
                    _ => return Err(err(line, "End Site outside of a joint block")),
                }
            }
            "OFFSET" => {
                let mut o = [0.0; 3];
                for (i, v) in o.iter_mut().enumerate() {
                    *v = w.number(&format!("OFFSET {}", ["x", "y", "z"][i]))?;
                }
                match stack.last() {
                    Some(Some(j)) => joints[*j].offset = o,
                    Some(None) => {
                        // The End Site belongs to the joint one level up.
                        if let Some(Some(j)) = stack.iter().rev().nth(1) {
                            joints[*j].end_site.get_or_insert(o);
                        }
                    }
                    None => return Err(err(line, "OFFSET outside of any block")),
                }
            }
            "CHANNELS" => {
                let Some(Some(j)) = stack.last().copied() else {
                    return Err(err(line, "CHANNELS outside of a joint block"));
                };
                let (l2, n) = w.expect("the channel count")?;
                let n: usize = n
                    .parse()
                    .ok()
                    .filter(|n| *n <= 6)
                    .ok_or_else(|| err(l2, format!("CHANNELS count \"{n}\" must be 0 to 6")))?;
                if !joints[j].channels.is_empty() {
                    return Err(err(
                        line,
                        format!("joint \"{}\" has CHANNELS twice", joints[j].name),
                    ));
                }
                let mut chans = Vec::with_capacity(n);
                for _ in 0..n {
                    let (l3, c) = w.expect("a channel name")?;
                    let ch = Channel::parse(c).ok_or_else(|| {
                        err(l3, format!("unknown channel \"{c}\" (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)"))
                    })?;
                    if chans.contains(&ch) {
                        return Err(err(l3, format!("channel \"{c}\" listed twice")));
                    }
                    chans.push(ch);
                }
                joints[j].first_channel = channel_count;
                channel_count += n;
                if channel_count > MAX_CHANNELS {
                    return Err(err(
                        line,
                        format!("more than the limit of {MAX_CHANNELS} channels"),
                    ));
                }
                joints[j].channels = chans;
            }
            "}" => {
                if stack.pop().is_none() {
                    return Err(err(line, "\"}\" without a matching \"{\""));
                }
            }
            _ => return Err(err(line, format!("unexpected \"{word}\" in the HIERARCHY"))),
        }
    }
    let end = lines.last().map_or(1, |l| l.0);
    if pending.is_some() || !stack.is_empty() {
        return Err(err(
            end,
            "the HIERARCHY ends inside an open block (a \"}\" is missing)",
        ));
    }
    if joints.is_empty() {
        return Err(err(end, "the HIERARCHY has no ROOT joint"));
    }
    Ok((joints, channel_count))
}

fn parse_motion(
    lines: &[(usize, &str)],
    motion_line: usize,
    channels: usize,
) -> Result<(usize, f32, Vec<f32>), Error> {
    let mut rest = lines.iter().filter(|(_, l)| !l.trim().is_empty());
    let header = |what: &str, rest: &mut dyn Iterator<Item = &(usize, &str)>| {
        let Some(&(line, text)) = rest.next() else {
            return Err(err(motion_line, format!("the file ends before \"{what}\"")));
        };
        let t = text.trim();
        let value = t
            .get(..what.len())
            .filter(|p| p.eq_ignore_ascii_case(what))
            .map(|_| t[what.len()..].trim())
            .ok_or_else(|| err(line, format!("expected \"{what} <number>\", found \"{t}\"")))?;
        Ok((line, value.to_string()))
    };
    let (line, n) = header("Frames:", &mut rest)?;
    let shown: String = n.chars().take(40).collect();
    let frames: usize = match n.parse::<u64>() {
        Ok(f) if f > MAX_FRAMES as u64 => {
            return Err(err(
                line,
                format!("Frames: {f} is more than the limit of {MAX_FRAMES}"),
            ))
        }
        Ok(f) => f as usize,
        Err(_) => {
            return Err(err(
                line,
                format!("Frames: \"{shown}\" is not a whole number"),
            ))
        }
    };
    if frames == 0 {
        return Err(err(line, "Frames: 0, the clip has no motion"));
    }
    if frames.saturating_mul(channels.max(1)) > MAX_VALUES {
        return Err(err(
            line,
            format!("{frames} frames of {channels} channels are more than the limit of {MAX_VALUES} values"),
        ));
    }
    let frames_line = line;
    let (line, ft) = header("Frame Time:", &mut rest)?;
    let shown: String = ft.chars().take(40).collect();
    let frame_time = parse_number(&ft)
        .filter(|t| (MIN_FRAME_TIME..=MAX_FRAME_TIME).contains(t))
        .ok_or_else(|| {
            let found = match ft.parse::<f64>() {
                Ok(x) => num(x),
                Err(_) => format!("\"{shown}\""),
            };
            err(
                line,
                format!(
                    "Frame Time {found} must be a number of seconds from {} to {} ({} to {} frames per second)",
                    num(MIN_FRAME_TIME),
                    num(MAX_FRAME_TIME),
                    num(1.0 / MAX_FRAME_TIME),
                    num((1.0 / MIN_FRAME_TIME).round()),
                ),
            )
        })?;
    let seconds = (frames - 1) as f64 * frame_time as f64;
    if seconds > MAX_SECONDS as f64 {
        return Err(err(
            frames_line,
            format!(
                "{frames} frames of {} s make a clip of {} s, longer than the limit of {} s",
                num(frame_time),
                num(seconds.round()),
                MAX_SECONDS
            ),
        ));
    }
    // Reserve no more than the text can hold (a value takes at least two bytes), so a short
    // file that announces many frames fails at its end, not at the allocation.
    let text_bytes: usize = lines.iter().map(|(_, l)| l.len() + 1).sum();
    let mut values = Vec::with_capacity((frames * channels).min(text_bytes / 2 + 1));
    let mut k = 0;
    for &(line, text) in rest {
        if k == frames {
            return Err(err(
                line,
                format!("more frames than the {frames} that \"Frames:\" announces"),
            ));
        }
        let before = values.len();
        for word in text.split_whitespace() {
            let v = value(word).map_err(|why| err(line, format!("frame {}: {why}", k + 1)))?;
            values.push(v);
            if values.len() - before > channels {
                break;
            }
        }
        let got = values.len() - before;
        if got != channels {
            let got = if got > channels {
                format!("more than {channels}")
            } else {
                got.to_string()
            };
            return Err(err(
                line,
                format!(
                    "frame {} has {got} values, but the HIERARCHY declares {channels} channels",
                    k + 1
                ),
            ));
        }
        k += 1;
    }
    if k < frames {
        let last = lines.last().map_or(motion_line, |l| l.0);
        return Err(err(
            last,
            format!("the file ends after {k} of the {frames} frames (truncated?)"),
        ));
    }
    Ok((frames, frame_time, values))
}
