"""The RaGNNarok GNN: three GraphSAGE layers 4 -> 16 -> 16 -> 1, sigmoid (705 parameters).

State-dict compatible with the authors' checkpoints and with PyG's ``SAGEConv``
(mean aggregation; ``lin_l`` with bias on the neighbour mean, ``lin_r`` without bias
on the node itself): ``h_i' = W_l mean_{j in N(i)} h_j + b_l + W_r h_i``, a node
without neighbours aggregating zeros.

Three engines give the same outputs (and :mod:`ragnnarok.pipeline.gnn_kernel`, the numpy path as a numba kernel):
- ``"torch"``: this module with sparse mean aggregation (``index_add_``), trainable;
- ``"numpy"``: a dense fast path (row-normalised adjacency times features) in float32
  numpy for per-frame inference, where graphs have a few hundred nodes;
- ``"pyg"``: torch_geometric's own ``SAGEConv`` layers loaded with the same weights.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

from ragnnarok.models.checkpoint import load_state_dict, mismatches

EXPECTED_SHAPES = {
    "conv1.lin_l.weight": (16, 4), "conv1.lin_l.bias": (16,), "conv1.lin_r.weight": (16, 4),
    "conv2.lin_l.weight": (16, 16), "conv2.lin_l.bias": (16,), "conv2.lin_r.weight": (16, 16),
    "conv3.lin_l.weight": (1, 16), "conv3.lin_l.bias": (1,), "conv3.lin_r.weight": (1, 16),
}
ENGINES = ("numpy", "torch", "pyg")


class SAGELayer(nn.Module):
    def __init__(self, in_ch: int, out_ch: int) -> None:
        super().__init__()
        self.lin_l = nn.Linear(in_ch, out_ch, bias=True)
        self.lin_r = nn.Linear(in_ch, out_ch, bias=False)

    def forward(self, x: torch.Tensor, edge_index: torch.Tensor) -> torch.Tensor:
        src, dst = edge_index[0], edge_index[1]
        agg = torch.zeros(x.shape[0], x.shape[1], dtype=x.dtype, device=x.device)
        agg.index_add_(0, dst, x[src])
        deg = torch.zeros(x.shape[0], dtype=x.dtype, device=x.device)
        deg.index_add_(0, dst, torch.ones_like(dst, dtype=x.dtype))
        agg = agg / deg.clamp(min=1.0)[:, None]
        return self.lin_l(agg) + self.lin_r(x)


class RaGNNarokGNN(nn.Module):
    """``forward(x (N, 4), edge_index (2, E)) -> p_valid (N,)``."""

    def __init__(self) -> None:
        super().__init__()
        self.conv1 = SAGELayer(4, 16)
        self.conv2 = SAGELayer(16, 16)
        self.conv3 = SAGELayer(16, 1)

    def logits(self, x: torch.Tensor, edge_index: torch.Tensor) -> torch.Tensor:
        h = torch.relu(self.conv1(x, edge_index))
        h = torch.relu(self.conv2(h, edge_index))
        return self.conv3(h, edge_index).squeeze(-1)

    def forward(self, x: torch.Tensor, edge_index: torch.Tensor) -> torch.Tensor:
        return torch.sigmoid(self.logits(x, edge_index))


def n_parameters(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())


def check_state_dict(sd: dict[str, torch.Tensor], source: str = "<state dict>") -> None:
    """Raise ``ValueError`` naming every missing, unexpected or wrongly shaped key."""
    if not isinstance(sd, dict):
        raise ValueError(f"{source}: expected a state dict (mapping of tensors), got {type(sd).__name__}")
    bad = mismatches(sd, EXPECTED_SHAPES)
    if bad:
        raise ValueError(f"{source}: not a RaGNNarok GNN checkpoint ({', '.join(bad)})")


def load_checkpoint(path: str | Path) -> RaGNNarokGNN:
    """Load a state dict with ``weights_only=True`` (a checkpoint cannot run code)."""
    sd = load_state_dict(path)
    check_state_dict(sd, str(path))
    model = RaGNNarokGNN()
    model.load_state_dict({k: v.float() for k, v in sd.items()})
    model.eval()
    return model


class DenseGNN:
    """Numpy float32 fast path of :class:`RaGNNarokGNN` on a dense neighbour matrix."""

    def __init__(self, model: RaGNNarokGNN) -> None:
        sd = {k: v.detach().cpu().numpy().astype(np.float32) for k, v in model.state_dict().items()}
        self.layers = [(sd[f"conv{i}.lin_l.weight"].T.copy(), sd[f"conv{i}.lin_l.bias"].copy(),
                        sd[f"conv{i}.lin_r.weight"].T.copy()) for i in (1, 2, 3)]

    def __call__(self, x: NDArray[np.float32], A: NDArray[np.bool_]) -> NDArray[np.float32]:
        """``x (N, 4)``, ``A[i, j]`` = j neighbour of i -> ``p_valid (N,)``."""
        if len(x) == 0:
            return np.zeros(0, np.float32)
        deg = A.sum(1, keepdims=True).astype(np.float32)
        M = A.astype(np.float32) / np.maximum(deg, 1.0)
        h = np.asarray(x, np.float32)
        for k, (Wl, bl, Wr) in enumerate(self.layers):
            h = (M @ h) @ Wl + bl + h @ Wr
            if k < 2:
                np.maximum(h, 0.0, out=h)
        z = h[:, 0]
        return (1.0 / (1.0 + np.exp(-z))).astype(np.float32)


def pyg_layers(model: RaGNNarokGNN):
    """torch_geometric ``SAGEConv`` layers carrying ``model``'s weights (for cross-checks)."""
    from torch_geometric.nn import SAGEConv

    convs = [SAGEConv(4, 16), SAGEConv(16, 16), SAGEConv(16, 1)]
    for i, c in enumerate(convs, 1):
        c.load_state_dict({k.split(".", 1)[1]: v for k, v in model.state_dict().items() if k.startswith(f"conv{i}.")})
        c.eval()
    return convs


def pyg_forward(convs, x: torch.Tensor, edge_index: torch.Tensor) -> torch.Tensor:
    h = torch.relu(convs[0](x, edge_index))
    h = torch.relu(convs[1](h, edge_index))
    return torch.sigmoid(convs[2](h, edge_index).squeeze(-1))
