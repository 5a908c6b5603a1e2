"""bfloat16 is used only where the CPU computes it natively (detected, never assumed)."""

from __future__ import annotations

import pytest

from ragnnarok import hardware


@pytest.mark.parametrize("flags, native", [({"avx2", "fma"}, False), ({"avx2", "amx_bf16", "amx_tile"}, True),
                                           ({"avx512f", "avx512_bf16"}, True), (set(), False)])
def test_native_bf16_follows_the_cpu_flags(monkeypatch, flags, native):
    monkeypatch.setattr(hardware, "cpu_flags", lambda: frozenset(flags))
    assert hardware.native_bf16() is native
    assert hardware.resolve_bf16("auto") is native
    assert hardware.resolve_bf16(True) is True and hardware.resolve_bf16(False) is False


def test_a_bad_bf16_choice_is_refused():
    with pytest.raises(ValueError, match="expected true, false or 'auto'"):
        hardware.resolve_bf16("fast")



@pytest.mark.parametrize("flags, family", [({"avx2", "fma"}, "avx2"), ({"avx2", "avx512f", "avx512bw"}, "avx512"),
                                           ({"avx2", "avx512bw", "avx512_vnni"}, "avx512_vnni"),
                                           ({"avx2", "avx_vnni"}, "avx_vnni"),
                                           ({"avx2", "avx512bw", "avx512_vnni", "amx_tile", "amx_int8"}, "amx"),
                                           ({"sse4_2"}, "other")])
def test_the_int8_kernel_family_is_the_widest_the_cpu_has(monkeypatch, flags, family):
    monkeypatch.setattr(hardware, "cpu_flags", lambda: frozenset(flags))
    assert hardware.int8_kernels() == family
    assert hardware.machine_record()["int8_kernels"] == family
