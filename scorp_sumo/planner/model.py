"""The SCORP planner network: a query-centric scene encoder and a multi-agent diffusion denoiser.

One self-contained file in the style of DiT's models.py. Shapes: B scenes, G candidates per scene,
A agents, M polylines of W points, L traffic lights, N = A + M + L scene tokens, T plan steps,
D width, H heads, K neighbours of a query.

Every token lives in its own local frame (agents: current pose; polylines: first point and first
segment; lights: stop point and lane heading) and carries only frame-free features; attention keys
and values get an embedding of each neighbour's pose *in the query's frame*, so the network is
invariant to the scene frame. The denoiser predicts the clean chunk of normalised controls
(x0-prediction) for all agents jointly; its tokens are the noisy chunks rolled out through the
dynamics in each agent's own frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from scorp_sumo.dynamics import ControlNormalizer
from scorp_sumo.planner.presets import PlannerConfig
from scorp_sumo.scene import SceneContext
from scorp_sumo.scene_arrays import AGENT_TYPES, MAP_TYPES, TL_STATES

POS_SCALE = 30.0  # metres -> O(1) network inputs
SPEED_SCALE = 10.0


ONEDNN_MIN_MACS = 1 << 21  # below this many multiply-adds a oneDNN call costs more than it saves (measured)
# Read once: torch.compile cannot trace torch.backends and would break its graph at every linear layer.
ONEDNN_AVAILABLE = torch.backends.mkldnn.is_available()
# The library of the linear layers, by the CPU rather than by a timing, so that a seed gives bit-identical
# runs in every process on a machine (a resumed run equals the uninterrupted one). Measured
# (`scripts/bench_planner.py` prints both rates): on one AMD EPYC oneDNN's float32 matmul ran 2.2x MKL's
# (torch's default) at 163 GFLOP/s on one thread, past AVX2's 32 flops a cycle, so with AVX-512, which MKL
# does not use on AMD; on one with AVX2 only, 0.8x.
USE_ONEDNN = ONEDNN_AVAILABLE and torch.backends.cpu.get_cpu_capability() == "AVX512"


def onednn(x: torch.Tensor, weight: torch.Tensor) -> bool:
    """Whether a linear layer on x runs through oneDNN: float32 on CPU without autocast, a matmul of at least
    ONEDNN_MIN_MACS, and a CPU where oneDNN is the faster library (USE_ONEDNN); it also fuses the bias (and a
    GELU) into its matmul."""
    return (x.device.type == "cpu" and x.dtype == weight.dtype == torch.float32
            and x.numel() * weight.shape[0] >= ONEDNN_MIN_MACS and not torch.is_autocast_enabled("cpu")
            and USE_ONEDNN)


def _onednn_linear_kernel(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None,
                          activation: str) -> torch.Tensor:
    return torch.ops.mkldnn._linear_pointwise(x, weight, bias, activation, [], "none" if activation == "gelu" else "")


# Inside torch.compile the oneDNN call is this opaque op: inductor's own lowering of mkldnn._linear_pointwise
# wants frozen, prepacked weights (`Planner.compile_sampling` keeps them as graph inputs), and without it the
# compiled graph would multiply through MKL, the slower library where USE_ONEDNN. Eager calls skip the op's
# dispatch cost.
_compiled_onednn_linear = torch.library.custom_op("scorp_sumo::onednn_linear", mutates_args=())(_onednn_linear_kernel)


@_compiled_onednn_linear.register_fake
def _(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None, activation: str) -> torch.Tensor:
    return x.new_empty((*x.shape[:-1], weight.shape[0]))


def onednn_linear(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None,
                  activation: str = "none") -> torch.Tensor:
    """x (..., I) @ weight (O, I)ᵀ + bias (O,), then ``activation`` ("none" or "gelu", erf) fused: (..., O)."""
    if torch.compiler.is_compiling():
        return _compiled_onednn_linear(x, weight, bias, activation)
    return _onednn_linear_kernel(x, weight, bias, activation)


class OneDNNLinear(torch.autograd.Function):
    """`onednn_linear` with its gradients as oneDNN matmuls too: the training and likelihood calls get the
    same kernel as planning."""

    @staticmethod
    def forward(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None) -> torch.Tensor:
        return onednn_linear(x, weight, bias)

    @staticmethod
    def setup_context(ctx, inputs, output) -> None:
        x, weight, bias = inputs
        ctx.save_for_backward(x, weight)
        ctx.has_bias = bias is not None

    @staticmethod
    @torch.autograd.function.once_differentiable
    def backward(ctx, grad: torch.Tensor):
        x, weight = ctx.saved_tensors
        rows = grad.reshape(-1, grad.shape[-1])  # (R, O)
        grad_x = onednn_linear(grad, weight.t(), None) if ctx.needs_input_grad[0] else None  # (..., I)
        grad_w = (onednn_linear(rows.t(), x.reshape(-1, x.shape[-1]).t(), None)  # (O, I)
                  if ctx.needs_input_grad[1] else None)
        grad_b = rows.sum(0) if ctx.has_bias and ctx.needs_input_grad[2] else None  # (O,)
        return grad_x, grad_w, grad_b


class Linear(nn.Linear):
    """nn.Linear (the same parameters and state dict) that runs through oneDNN where `onednn` allows."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not onednn(x, self.weight):
            return super().forward(x)
        if torch.is_grad_enabled():
            return OneDNNLinear.apply(x, self.weight, self.bias)
        return onednn_linear(x, self.weight, self.bias)


class MLP(nn.Sequential):
    """Linear, GELU (erf), Linear, with the state dict of that nn.Sequential; without autograd the first
    linear and the GELU are one oneDNN call where `onednn` allows."""

    def __init__(self, d_in: int, d_hidden: int, d_out: int) -> None:
        super().__init__(Linear(d_in, d_hidden), nn.GELU(), Linear(d_hidden, d_out))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        first = self[0]
        if onednn(x, first.weight) and not torch.is_grad_enabled():
            return self[2](onednn_linear(x, first.weight, first.bias, "gelu"))
        return super().forward(x)


def modulate(x: torch.Tensor, shift: torch.Tensor, scale_plus_one: torch.Tensor) -> torch.Tensor:
    """x * (1 + scale) + shift in one kernel; the tables of `Denoiser.step_modulations` hold 1 + scale."""
    return torch.addcmul(shift, x, scale_plus_one)


def scale_ones(like: torch.Tensor, chunks: int, scales: tuple[int, ...]) -> torch.Tensor:
    """(chunks * D,) ones at the ``scales`` chunks, D = like.shape[-1]: added to a row of AdaLN modulation it
    holds 1 + scale there, so `modulate` is one kernel per call, not three."""
    ones = like.new_zeros(chunks, like.shape[-1])
    ones[list(scales)] = 1
    return ones.flatten()


def all_or_none(mask: torch.Tensor) -> torch.Tensor | None:
    """None where every entry is valid (the usual case after `SceneContext.trimmed`): attention then skips
    the masking work, with the same result."""
    return None if bool(mask.all()) else mask


def relative_pose(query: torch.Tensor, key: torch.Tensor) -> torch.Tensor:
    """Features of key poses (..., Q, K, 3) in the frames of query poses (..., Q, 3): (..., Q, K, 5)."""
    c, s = torch.cos(query[..., None, 2]), torch.sin(query[..., None, 2])  # (..., Q, 1)
    dx, dy = key[..., 0] - query[..., None, 0], key[..., 1] - query[..., None, 1]  # (..., Q, K)
    dpsi = key[..., 2] - query[..., None, 2]
    lx, ly = (c * dx + s * dy) / POS_SCALE, (-s * dx + c * dy) / POS_SCALE
    dist = torch.sqrt(lx * lx + ly * ly + 1e-12)
    return torch.stack([lx, ly, torch.cos(dpsi), torch.sin(dpsi), dist], dim=-1)  # (..., Q, K, 5)


def gather(x: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """Rows ``index`` (B, Q, K) of x (B, N, ...) -> (B, Q, K, ...)."""
    b, q, k = index.shape
    rows = (index + torch.arange(b, device=index.device)[:, None, None] * x.shape[1]).flatten()  # (B*Q*K,)
    return x.flatten(0, 1).index_select(0, rows).reshape(b, q, k, *x.shape[2:])


def nearest(query_pos: torch.Tensor, key_pos: torch.Tensor, key_valid: torch.Tensor,
            k: int) -> tuple[torch.Tensor, torch.Tensor]:
    """The k nearest valid keys of each query, nearest first and equal distances in key order (the road
    mixer depends on the order, and padding after the keys must not change it): index (B, Q, k) and mask
    (B, Q, k); k is cut to N."""
    dist = torch.cdist(query_pos, key_pos, compute_mode="donot_use_mm_for_euclid_dist")  # (B, Q, N) exact
    dist = dist.masked_fill(~key_valid[:, None, :], math.inf)
    dist, index = dist.sort(dim=-1, stable=True)  # (B, Q, N)
    k = min(k, key_pos.shape[1])
    return index[..., :k], torch.isfinite(dist[..., :k])


def chunk_features(speed: torch.Tensor, controls: torch.Tensor, dt: float) -> torch.Tensor:
    """A control chunk rolled out from an agent's own frame (origin, heading 0, initial speed (...)) as the
    denoiser's per-step features: controls (..., T, 2) physical -> (..., T, 5) x/POS_SCALE, y/POS_SCALE,
    cos ψ, sin ψ, v/SPEED_SCALE. The kinematics of `dynamics.rollout`, keeping the cos and sin it needs
    for the positions instead of wrapping ψ and taking them again."""
    heading = torch.cumsum(controls[..., 1], dim=-1) * dt  # (..., T)
    speed = speed[..., None] + torch.cumsum(controls[..., 0], dim=-1) * dt  # (..., T)
    cos, sin = torch.cos(heading), torch.sin(heading)  # (..., T)
    x = torch.cumsum(speed * cos, dim=-1) * (dt / POS_SCALE)  # (..., T)
    y = torch.cumsum(speed * sin, dim=-1) * (dt / POS_SCALE)
    return torch.stack([x, y, cos, sin, speed / SPEED_SCALE], dim=-1)  # (..., T, 5)


def step_embedding(step: torch.Tensor, dim: int, max_period: float = 10_000.0) -> torch.Tensor:
    """Sinusoidal embedding of diffusion steps (...) -> (..., dim)."""
    half = dim // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, device=step.device, dtype=torch.float32) / half)
    args = step.float()[..., None] * freqs  # (..., half)
    return torch.cat([torch.cos(args), torch.sin(args)], dim=-1)  # (..., dim)


class RelativeAttention(nn.Module):
    """Attention of each query over its own set of neighbours, whose keys and values are a token part
    plus a linear projection (``to_rel``, no bias) of the neighbour's relative-pose embedding.

    Three forms, all batched matmuls (no (…, Q, K, H, Dh) broadcast products):
    `gathered` (encoder: every query its own K tokens), `self_attend` (denoiser agents: all A agents,
    the relative part cached per plan) and `cached` (denoiser cross-attention: keys and values fixed
    for the whole plan). The relative part is never projected per (query, neighbour): by linearity
    q·(W r) = (Wᵀq)·r and Σ a (W r) = W (Σ a r), so the query is projected instead and the weighted
    sum of the embeddings is projected once.
    """

    def __init__(self, dim: int, heads: int) -> None:
        super().__init__()
        self.heads = heads
        self.to_q = Linear(dim, dim)
        self.to_kv = Linear(dim, 2 * dim)
        self.to_rel = Linear(dim, 2 * dim, bias=False)
        self.out = Linear(dim, dim)

    def _queries(self, x: torch.Tensor) -> torch.Tensor:
        q = self.to_q(x).unflatten(-1, (self.heads, -1))  # (..., Q, H, Dh)
        return q / math.sqrt(q.shape[-1])

    @staticmethod
    def _weights(logits: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
        """Softmax over the last dim; rows without any valid neighbour get zero weights, not an average of
        padding. ``mask`` None: every neighbour is valid (`all_or_none`), no masking work."""
        if mask is None:
            return logits.softmax(dim=-1)
        logits = logits.masked_fill(~mask, torch.finfo(logits.dtype).min)
        return logits.softmax(dim=-1) * mask

    def gathered(self, h: torch.Tensor, index: torch.Tensor, rel: torch.Tensor,
                 mask: torch.Tensor | None) -> torch.Tensor:
        """h (B, N, D) tokens, index (B, N, K) each query's neighbours, rel (B, N, K, D), mask (B, N, K) or None
        -> (B, N, D). Token logits come from one (N, N) matmul per head, picked at the neighbours; the
        weights are scattered back into an (N, N) matrix for the values (cheaper than gathering
        (N, K, 2D) keys and values when K is a good part of N)."""
        b, n = index.shape[:2]
        q = self._queries(h).transpose(1, 2)  # (B, H, N, Dh)
        keys, values = self.to_kv(h).unflatten(-1, (2, self.heads, -1)).unbind(-3)  # (B, N, H, Dh)
        w_k, w_v = self.to_rel.weight.unflatten(0, (2, self.heads, -1)).unbind(0)  # (H, Dh, D) each
        picked = index[:, None].expand(-1, self.heads, -1, -1)  # (B, H, N, K)
        logits = (q @ keys.permute(0, 2, 3, 1)).gather(-1, picked)  # (B, H, N, K)
        q_rel = torch.einsum("bhne,hed->bnhd", q, w_k)  # (B, N, H, D)
        logits = logits + (q_rel @ rel.transpose(-1, -2)).transpose(1, 2)  # (B, H, N, K)
        attn = self._weights(logits, None if mask is None else mask[:, None])  # (B, H, N, K)
        dense = attn.new_zeros(b, self.heads, n, n).scatter_add_(-1, picked, attn)  # (B, H, N, N)
        out = dense @ values.transpose(1, 2)  # (B, H, N, Dh)
        out = out.transpose(1, 2) + torch.einsum("bnhd,hed->bnhe", attn.transpose(1, 2) @ rel, w_v)  # (B, N, H, Dh)
        return self.out(out.flatten(-2))  # (B, N, D)

    def relative_cache(self, rel: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Relative keys and values of ``self_attend`` from agent-pair embeddings rel (B, A, A, D), laid out
        for its matmuls once per plan: (B, A, H, Dh, A) and (B, A, H, A, Dh)."""
        k, v = self.to_rel(rel).unflatten(-1, (2, self.heads, -1)).unbind(-3)  # (B, A, A, H, Dh)
        return k.permute(0, 1, 3, 4, 2).contiguous(), v.permute(0, 1, 3, 2, 4).contiguous()

    def scene_cache(self, tokens: torch.Tensor, index: torch.Tensor,
                    rel: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Keys and values of ``cached`` from the scene tokens (B, N, D), each agent's K of them (index
        (B, A, K)) and their relative embeddings (B, A, K, D), laid out once per plan: (B, A, H, Dh, K) and
        (B, A, H, K, Dh). The N tokens are projected before the gather: once each, not once per agent."""
        kv = gather(self.to_kv(tokens), index) + self.to_rel(rel)  # (B, A, K, 2D)
        k, v = kv.unflatten(-1, (2, self.heads, -1)).unbind(-3)  # (B, A, K, H, Dh)
        return k.permute(0, 1, 3, 4, 2).contiguous(), v.permute(0, 1, 3, 2, 4).contiguous()

    def self_attend(self, h: torch.Tensor, rel_kv: tuple[torch.Tensor, torch.Tensor],
                    mask: torch.Tensor | None) -> torch.Tensor:
        """h (B, G, A, D) agent tokens, rel_kv from `relative_cache`, mask (B, 1, A, A) [query, key] or None
        -> (B, G, A, D)."""
        k_rel, v_rel = rel_kv  # (B, A, H, Dh, A), (B, A, H, A, Dh)
        q = self._queries(h).transpose(2, 3)  # (B, G, H, A, Dh)
        k, v = self.to_kv(h).unflatten(-1, (2, self.heads, -1)).unbind(-3)  # (B, G, A, H, Dh)
        logits = q @ k.permute(0, 1, 3, 4, 2)  # (B, G, H, A, A)
        logits = logits + (q.permute(0, 3, 2, 1, 4) @ k_rel).permute(0, 3, 2, 1, 4)  # (B, G, H, A, A)
        attn = self._weights(logits, None if mask is None else mask[:, :, None])  # (B, G, H, A, A)
        out = attn @ v.transpose(2, 3)  # (B, G, H, A, Dh)
        out = out + (attn.permute(0, 3, 2, 1, 4) @ v_rel).permute(0, 3, 2, 1, 4)  # (B, G, H, A, Dh)
        return self.out(out.transpose(2, 3).flatten(-2))  # (B, G, A, D)

    def cached(self, h: torch.Tensor, kv: tuple[torch.Tensor, torch.Tensor],
               mask: torch.Tensor | None) -> torch.Tensor:
        """h (B, G, A, D), kv from `scene_cache`, mask (B, 1, A, K) or None -> (B, G, A, D)."""
        k, v = kv  # (B, A, H, Dh, K), (B, A, H, K, Dh)
        q = self._queries(h).permute(0, 2, 3, 1, 4)  # (B, A, H, G, Dh)
        attn = self._weights(q @ k, None if mask is None else mask[:, 0, :, None, None, :])  # (B, A, H, G, K)
        out = attn @ v  # (B, A, H, G, Dh)
        return self.out(out.permute(0, 3, 1, 2, 4).flatten(-2))  # (B, G, A, D)


class EncoderLayer(nn.Module):
    """Pre-LN query-centric self-attention over the k nearest scene tokens, then an MLP."""

    def __init__(self, dim: int, heads: int) -> None:
        super().__init__()
        self.norm1, self.norm2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.attn = RelativeAttention(dim, heads)
        self.mlp = MLP(dim, 4 * dim, dim)

    def forward(self, x: torch.Tensor, index: torch.Tensor, rel: torch.Tensor,
                mask: torch.Tensor | None) -> torch.Tensor:
        x = x + self.attn.gathered(self.norm1(x), index, rel, mask)  # (B, N, D)
        return x + self.mlp(self.norm2(x))  # (B, N, D)


class SceneEncoder(nn.Module):
    """Agent, polyline and traffic-light tokens from the current step, mixed by query-centric attention."""

    def __init__(self, cfg: PlannerConfig) -> None:
        super().__init__()
        d = cfg.dim
        self.knn = cfg.encoder_knn
        self.agent_in = MLP(3, d, d)  # speed, length, width
        self.agent_type = nn.Embedding(len(AGENT_TYPES), d)
        self.controlled = nn.Embedding(2, d)
        self.point_in = MLP(4, d, d)  # point (x, y) and direction of its segment, in the polyline frame
        self.polyline_out = MLP(d, d, d)
        self.map_type = nn.Embedding(len(MAP_TYPES), d)
        self.light_state = nn.Embedding(len(TL_STATES), d)
        self.kind = nn.Embedding(3, d)  # agent / polyline / light
        self.rel = MLP(5, d, d)
        self.layers = nn.ModuleList(EncoderLayer(d, cfg.heads) for _ in range(cfg.encoder_layers))
        self.norm = nn.LayerNorm(d)

    def polylines(self, points: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
        """PointNet-style polyline tokens: points (B, M, W, 2), valid (B, M, W) -> (B, M, D)."""
        seg = torch.diff(points, dim=-2, append=points[..., -1:, :] * 2 - points[..., -2:-1, :])  # (B, M, W, 2)
        direction = seg / seg.norm(dim=-1, keepdim=True).clamp_min(1e-6)
        h = self.point_in(torch.cat([points / POS_SCALE, direction], dim=-1))  # (B, M, W, D)
        h = h.masked_fill(~valid[..., None], -math.inf).amax(dim=-2)  # (B, M, D)
        h = torch.where(valid.any(-1, keepdim=True), h, torch.zeros_like(h))  # empty slots: no -inf
        return self.polyline_out(h)  # (B, M, D)

    def forward(self, ctx: SceneContext) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """-> tokens (B, N, D), poses (B, N, 3) in the scene frame, validity (B, N)."""
        agent_feat = torch.cat([ctx.agent_speed[..., None] / SPEED_SCALE, ctx.agent_size / 5.0], dim=-1)
        agents = (self.agent_in(agent_feat) + self.agent_type(ctx.agent_type)
                  + self.controlled(ctx.agent_controlled.long()) + self.kind.weight[0])  # (B, A, D)
        polylines = (self.polylines(ctx.map_points, ctx.map_valid) + self.map_type(ctx.map_type)
                     + self.kind.weight[1])  # (B, M, D)
        lights = self.light_state(ctx.tl_state) + self.kind.weight[2]  # (B, L, D)
        x = torch.cat([agents, polylines, lights], dim=1)  # (B, N, D)
        pose = torch.cat([ctx.agent_pose, ctx.map_pose, ctx.tl_pose], dim=1)  # (B, N, 3)
        valid = torch.cat([ctx.agent_valid, ctx.map_valid.any(-1), ctx.tl_valid], dim=1)  # (B, N)
        index, mask = nearest(pose[..., :2], pose[..., :2], valid, self.knn)  # (B, N, K)
        rel = self.rel(relative_pose(pose, gather(pose, index)))  # (B, N, K, D), shared by all layers
        mask = all_or_none(mask)
        for layer in self.layers:
            x = layer(x, index, rel, mask)  # (B, N, D)
        return self.norm(x), pose, valid


class RoadMixer(nn.Module):
    """MLP-Mixer over an agent's nearby road tokens, pooled into one dense road feature per agent."""

    def __init__(self, tokens: int, dim: int, token_hidden: int, channel_hidden: int) -> None:
        super().__init__()
        self.tokens = tokens
        self.norm1, self.norm2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.token_mix = MLP(tokens, token_hidden, tokens)
        self.channel_mix = MLP(dim, channel_hidden, dim)

    def forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """x (B, A, K, D) with mask (B, A, K), K <= tokens -> (B, A, D)."""
        pad = self.tokens - x.shape[-2]
        x = nn.functional.pad(x * mask[..., None], (0, 0, 0, pad))  # (B, A, tokens, D)
        mask = nn.functional.pad(mask, (0, pad))  # (B, A, tokens)
        x = x + self.token_mix(self.norm1(x).transpose(-1, -2)).transpose(-1, -2)  # (B, A, tokens, D)
        x = x + self.channel_mix(self.norm2(x))  # (B, A, tokens, D)
        weight = mask[..., None].float()
        return (x * weight).sum(-2) / weight.sum(-2).clamp_min(1.0)  # (B, A, D)


class DenoiserBlock(nn.Module):
    """Attention (agent self-attention or cross-attention to the scene) and an MLP, each modulated
    by AdaLN-Zero (shift, scale, gate from the conditioning; gates start at zero) or plain pre-LN."""

    def __init__(self, dim: int, heads: int, adaln: bool) -> None:
        super().__init__()
        self.adaln = adaln
        self.norm1 = nn.LayerNorm(dim, elementwise_affine=not adaln)
        self.norm2 = nn.LayerNorm(dim, elementwise_affine=not adaln)
        self.attn = RelativeAttention(dim, heads)
        self.mlp = MLP(dim, 4 * dim, dim)
        self.modulation = nn.Sequential(nn.SiLU(), Linear(dim, 6 * dim)) if adaln else None

    def forward(self, x: torch.Tensor, mod: torch.Tensor | None, mask: torch.Tensor | None,
                rel_kv: tuple[torch.Tensor, torch.Tensor] | None,
                scene_kv: tuple[torch.Tensor, torch.Tensor] | None) -> torch.Tensor:
        """x (B, G, A, D), mod (B, G or 1, A, 6D) this block's AdaLN modulation, its scales as 1 + scale
        (None without AdaLN);
        self-attention when scene_kv is None (rel_kv from `RelativeAttention.relative_cache`), else
        cross-attention to the cached scene (`RelativeAttention.scene_cache`)."""
        if mod is not None:
            shift1, scale1, gate1, shift2, scale2, gate2 = mod.chunk(6, dim=-1)
            h = modulate(self.norm1(x), shift1, scale1)  # (B, G, A, D)
        else:
            h = self.norm1(x)
        a = self.attn.self_attend(h, rel_kv, mask) if scene_kv is None else self.attn.cached(h, scene_kv, mask)
        if mod is None:
            x = x + a
            return x + self.mlp(self.norm2(x))  # (B, G, A, D)
        x = torch.addcmul(x, gate1, a)  # (B, G, A, D)
        return torch.addcmul(x, gate2, self.mlp(modulate(self.norm2(x), shift2, scale2)))  # (B, G, A, D)


def per_candidate(table: torch.Tensor, which: torch.Tensor | None) -> torch.Tensor:
    """A modulation table (B, U, A, E) over the U distinct steps -> (B, G, A, E) per candidate (which (B, G)
    index into U), or (B, 1, A, E) broadcast over G when which is None (one step for all)."""
    if which is None:
        return table
    return table[torch.arange(table.shape[0], device=table.device)[:, None], which]


@dataclass
class SceneEncoding:
    """Everything the denoiser needs that does not depend on the noisy chunk: computed once per plan
    and reused for all candidates and denoising steps. Batch dims are (B, 1) so G broadcasts."""

    agent_embed: torch.Tensor  # (B, 1, A, D) the denoiser's agent_in of the encoder output for each agent
    agent_speed: torch.Tensor  # (B, 1, A) initial speed of the rollout in each agent's frame
    road: torch.Tensor  # (B, 1, A, D) MLP-Mixer road feature
    self_mask: torch.Tensor | None  # (B, 1, A, A); None: all valid (`all_or_none`)
    cross_mask: torch.Tensor | None  # (B, 1, A, K); None: all valid
    rel_kv: list[tuple[torch.Tensor, torch.Tensor] | None]  # per self block: RelativeAttention.relative_cache
    scene_kv: list[tuple[torch.Tensor, torch.Tensor] | None]  # per cross block: RelativeAttention.scene_cache
    # AdaLN modulation (scales as 1 + scale) of every step 1..K per modulated layer (blocks, then the final
    # norm), (B, K, A, E):
    # a plan's K denoising calls need them all, so they are one matmul per layer instead of K (`step_modulations`).
    modulation: list[torch.Tensor] | None = None

    def select(self, rows: torch.Tensor) -> SceneEncoding:
        """The encoding with batch rows ``rows`` (R,) long of this one: scenes encoded once for several pairs
        (a post-training mini-batch); gradients flow back to the shared rows."""
        def pick(x: torch.Tensor | None) -> torch.Tensor | None:
            return None if x is None else x.index_select(0, rows)

        def pick_pair(kv: tuple[torch.Tensor, torch.Tensor] | None) -> tuple[torch.Tensor, torch.Tensor] | None:
            return None if kv is None else (pick(kv[0]), pick(kv[1]))

        return SceneEncoding(
            agent_embed=pick(self.agent_embed), agent_speed=pick(self.agent_speed), road=pick(self.road),
            self_mask=pick(self.self_mask), cross_mask=pick(self.cross_mask),
            rel_kv=[pick_pair(kv) for kv in self.rel_kv], scene_kv=[pick_pair(kv) for kv in self.scene_kv],
            modulation=None if self.modulation is None else [pick(m) for m in self.modulation])


class Denoiser(nn.Module):
    def __init__(self, cfg: PlannerConfig) -> None:
        super().__init__()
        d = cfg.dim
        self.cfg = cfg
        self.step_mlp = MLP(d, d, d)
        self.traj_in = MLP(cfg.plan_steps * 7, d, d)
        self.agent_in = Linear(d, d)
        self.rel_agent = MLP(5, d, d)
        self.rel_scene = MLP(5, d, d)
        self.mixer = RoadMixer(cfg.mixer_tokens, d, cfg.mixer_token_hidden, cfg.mixer_channel_hidden)
        self.blocks = nn.ModuleList(DenoiserBlock(d, cfg.heads, cfg.adaln) for _ in range(2 * cfg.denoiser_rounds))
        self.final_norm = nn.LayerNorm(d, elementwise_affine=not cfg.adaln)
        self.final_modulation = nn.Sequential(nn.SiLU(), Linear(d, 2 * d)) if cfg.adaln else None
        self.out = Linear(d, cfg.plan_steps * 2)

    def prepare(self, ctx: SceneContext, tokens: torch.Tensor, pose: torch.Tensor,
                valid: torch.Tensor) -> SceneEncoding:
        a = ctx.agent_valid.shape[1]
        agent_pose = ctx.agent_pose  # (B, A, 3)
        self_rel = self.rel_agent(relative_pose(agent_pose, agent_pose[:, None].expand(-1, a, -1, -1)))  # (B,A,A,D)
        self_mask = ctx.agent_valid[:, None, :].expand(-1, a, -1)  # (B, A, A)
        index, cross_mask = nearest(agent_pose[..., :2], pose[..., :2], valid, self.cfg.cross_knn)  # (B, A, K)
        cross_rel = self.rel_scene(relative_pose(agent_pose, gather(pose, index)))  # (B, A, K, D)
        # The mixer densifies the nearest *road* tokens (polylines only).
        is_road = torch.zeros_like(valid)
        is_road[:, a:a + ctx.map_valid.shape[1]] = True
        road_index, road_mask = nearest(agent_pose[..., :2], pose[..., :2], valid & is_road, self.cfg.mixer_tokens)
        road_rel = self.rel_scene(relative_pose(agent_pose, gather(pose, road_index)))  # (B, A, Km, D)
        road = self.mixer(gather(tokens, road_index) + road_rel, road_mask)  # (B, A, D)
        rel_kv: list[torch.Tensor | None] = []
        scene_kv: list[torch.Tensor | None] = []
        for i, block in enumerate(self.blocks):
            if i % 2 == 0:  # agent self-attention
                rel_kv.append(block.attn.relative_cache(self_rel))
                scene_kv.append(None)
            else:  # cross-attention to the scene: keys/values are fixed for the whole plan
                rel_kv.append(None)
                scene_kv.append(block.attn.scene_cache(tokens, index, cross_rel))
        self_mask, cross_mask = all_or_none(self_mask[:, None]), all_or_none(cross_mask[:, None])
        return SceneEncoding(
            agent_embed=self.agent_in(tokens[:, None, :a]), agent_speed=ctx.agent_speed[:, None], road=road[:, None],
            self_mask=self_mask, cross_mask=cross_mask, rel_kv=rel_kv, scene_kv=scene_kv)

    def step_modulations(self, road: torch.Tensor, steps: torch.Tensor) -> list[torch.Tensor]:
        """AdaLN modulation of each modulated layer (the blocks, then the final norm) for diffusion steps (U,)
        or (B, G) and road features (B, 1, A, D): (B, U or G, A, E) each, its scale chunks as 1 + scale
        (`modulate`)."""
        cond = self.step_mlp(step_embedding(steps, self.cfg.dim)).unsqueeze(-2) + road  # (B, U or G, A, D)
        block_ones = scale_ones(cond, 6, (1, 4))  # shift1, scale1, gate1, shift2, scale2, gate2
        tables = [block.modulation(cond) + block_ones for block in self.blocks]  # (B, U or G, A, 6D) each
        return tables + [self.final_modulation(cond) + scale_ones(cond, 2, (1,))]  # shift, scale: (..., 2D)

    def forward(self, enc: SceneEncoding, noisy: torch.Tensor, step: torch.Tensor,
                normalizer: ControlNormalizer) -> torch.Tensor:
        """noisy normalised controls (B, G, A, T, 2), step (B, G) in 1..K -> clean chunk (B, G, A, T, 2)."""
        rolled = chunk_features(enc.agent_speed, normalizer.denormalize(noisy), self.cfg.dt)  # (B, G, A, T, 5)
        feats = torch.cat([rolled, noisy], dim=-1)  # (B, G, A, T, 7)
        steps, which = torch.unique(step, return_inverse=True)  # (U,), (B, G)
        x = self.traj_in(feats.flatten(-2)) + enc.agent_embed  # (B, G, A, D)
        # The modulation depends on (step, agent) only: computed per distinct step where there are fewer of
        # those than candidates (planning: all K tables made once per plan; a whole chain's likelihood), per
        # candidate otherwise (training and likelihood mini-batches: one step each, U of them in the batch).
        if self.cfg.adaln and (enc.modulation is not None or len(steps) < step.shape[1]):
            tables = ([m[:, steps - 1] for m in enc.modulation] if enc.modulation is not None
                      else self.step_modulations(enc.road, steps))  # (B, U, A, E) per layer
            mods = [per_candidate(t, None if len(steps) == 1 else which) for t in tables]  # (B, G or 1, A, E)
        elif self.cfg.adaln:
            mods = self.step_modulations(enc.road, step)  # (B, G, A, E) per layer
        else:  # ablation: the step enters the tokens; the road only through cross-attention
            x = x + self.step_mlp(step_embedding(steps, self.cfg.dim))[which][..., None, :]  # (B, G, A, D)
            mods = [None] * (len(self.blocks) + 1)
        for block, mod, rel_kv, scene_kv in zip(self.blocks, mods[:-1], enc.rel_kv, enc.scene_kv, strict=True):
            mask = enc.self_mask if scene_kv is None else enc.cross_mask
            x = block(x, mod, mask, rel_kv, scene_kv)  # (B, G, A, D)
        h = self.final_norm(x)
        if mods[-1] is not None:
            shift, scale = mods[-1].chunk(2, dim=-1)
            h = modulate(h, shift, scale)  # (B, G, A, D)
        return self.out(h).unflatten(-1, (-1, 2))  # (B, G, A, T, 2)


class PlannerModel(nn.Module):
    """Scene encoder + denoiser. ``forward`` is the training path (encode and denoise once);
    planning calls `encode` once and `denoise` K times."""

    def __init__(self, cfg: PlannerConfig, normalizer: ControlNormalizer | None = None) -> None:
        super().__init__()
        self.cfg = cfg
        self.encoder = SceneEncoder(cfg)
        self.denoiser = Denoiser(cfg)
        self.normalizer = normalizer if normalizer is not None else ControlNormalizer()
        self.initialize_weights()

    def initialize_weights(self) -> None:
        def basic(module: nn.Module) -> None:
            if isinstance(module, nn.Linear):
                nn.init.xavier_uniform_(module.weight)
                if module.bias is not None:
                    nn.init.zeros_(module.bias)
            elif isinstance(module, nn.Embedding):
                nn.init.normal_(module.weight, std=0.02)

        self.apply(basic)
        # AdaLN-Zero: every residual branch starts closed, so each block starts as the identity.
        for block in self.denoiser.blocks:
            if block.modulation is not None:
                nn.init.zeros_(block.modulation[-1].weight)
                nn.init.zeros_(block.modulation[-1].bias)
        if self.denoiser.final_modulation is not None:
            nn.init.zeros_(self.denoiser.final_modulation[-1].weight)
            nn.init.zeros_(self.denoiser.final_modulation[-1].bias)
        # Zero output layer: an untrained model predicts the mean controls.
        nn.init.zeros_(self.denoiser.out.weight)
        nn.init.zeros_(self.denoiser.out.bias)

    def encode(self, ctx: SceneContext, every_step: bool = False) -> SceneEncoding:
        """The scene for the denoiser; ``every_step``: with the AdaLN modulation of all K steps (for calls that
        denoise at every step, as planning does; a training step at one random step per sample does not)."""
        tokens, pose, valid = self.encoder(ctx)  # (B, N, D), (B, N, 3), (B, N)
        enc = self.denoiser.prepare(ctx, tokens, pose, valid)
        if every_step and self.cfg.adaln:
            steps = torch.arange(1, self.cfg.diffusion_steps + 1, device=tokens.device)  # (K,)
            enc.modulation = self.denoiser.step_modulations(enc.road, steps)  # (B, K, A, E) per layer
        return enc

    def denoise(self, enc: SceneEncoding, noisy: torch.Tensor, step: torch.Tensor) -> torch.Tensor:
        """(B, G, A, T, 2) noisy, (B, G) steps -> (B, G, A, T, 2) predicted clean normalised chunk."""
        return self.denoiser(enc, noisy, step, self.normalizer)

    def forward(self, ctx: SceneContext, noisy: torch.Tensor, step: torch.Tensor) -> torch.Tensor:
        return self.denoise(self.encode(ctx), noisy, step)
